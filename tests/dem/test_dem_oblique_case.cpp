// The oblique part of a `dem` case (io/dem_oblique.cpp): dem.tangential, the tan_luding ratio
// properties under their LIGGGHTS names, dem.rolling_friction and coefficientRollingFriction —
// read where a code has them, refused with the key and the reason elsewhere.
#include <catch2/catch.hpp>

#include "engine/collide.hpp"
#include "dem_case.hpp"

using namespace luding;
using nlohmann::json;

using namespace dem_case;  // parsed, error_of, exported

namespace {
json oblique_case(const json& dem, const json& contact_extra = json::object(), double angle = 45.0) {
  json c = {{"bodies", {{{"radius", 0.001}, {"density", 2500}}, {{"radius", 0.001}, {"density", 2500}}}},
            {"contact",
             {{"elasticStiffness", 1e4},
              {"coefficientMaxElasticStiffness", 5},
              {"coefficientAdhesionStiffness", 0.5},
              {"coefficientPlasticityDepth", 0.05},
              {"coefficientRestitution", 0.8},
              {"coefficientFriction", 0.5}}},
            {"impact", {{"velocity", 1.0}, {"angle_deg", angle}}},
            {"dem", dem}};
  for (const auto& [k, v] : contact_extra.items()) c["contact"][k] = v;
  if (dem.is_null()) c.erase("dem");
  return c;
}

const json kLuding = {{"code", "liggghts-luding"}, {"dt", 6.4e-7}};
}  // namespace

TEST_CASE("oblique dem case: keys a code does not read are refused by name", "[dem][io][oblique]") {
  CHECK_THAT(error_of(oblique_case(kLuding, {{"coeffFrictionStiffness", 0.4}})),
             Catch::Contains("contact.coeffFrictionStiffness: a ratio property of LIGGGHTS tan_luding"));
  CHECK_THAT(error_of(oblique_case({{"code", "yade"}, {"dt", 6.4e-7}}, {{"FrictionViscosity", 0.4}})),
             Catch::Contains("contact.FrictionViscosity"));
  // Without dem the two ratios are the continuum's k_t/k1 and γ_t/γ_n (docs/fit.md "Friction calibration").
  CHECK(error_of(oblique_case(json(nullptr), {{"FrictionViscosity", 0.4}})).empty());
  CHECK_THAT(error_of(oblique_case({{"code", "mercurydpm"}, {"dt", 6.4e-7}, {"tangential", "history"}})),
             Catch::Contains("dem.tangential: only for liggghts-luding and liggghts-hysteresis (mercurydpm"));
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-hysteresis"}, {"dt", 6.4e-7}, {"tangential", "tan_luding"}})),
             Catch::Contains("dem.tangential: tan_luding needs LIGGGHTS model luding"));
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-luding"}, {"dt", 6.4e-7}, {"tangential", "tan_ludin"}})),
             Catch::Contains("dem.tangential"));
  CHECK_THAT(error_of(oblique_case(json(nullptr), {{"coefficientRollingFriction", 0.1}})),
             Catch::Contains("contact.coefficientRollingFriction: acts only in a dem replay"));
  CHECK_THAT(error_of(oblique_case(kLuding, {{"coefficientRollingFriction", 0.1}})),
             Catch::Contains("contact.coefficientRollingFriction"));
  CHECK_THAT(error_of(oblique_case({{"code", "mercurydpm"}, {"dt", 6.4e-7}, {"rolling_friction", "epsd2"}})),
             Catch::Contains("dem.rolling_friction: only for liggghts-luding") &&
                 Catch::Contains("SlidingFrictionSpecies has none"));
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-luding"}, {"dt", 6.4e-7}, {"rolling_friction", "epsd3"}})),
             Catch::Contains("dem.rolling_friction: \"epsd3\" is a LIGGGHTS 3.8.0 rolling model that ludingcal "
                             "does not replay"));
  // rolling_friction luding: its two properties are required, refused where they do not act.
  const json rl = {{"code", "liggghts-luding"}, {"dt", 6.4e-7}, {"rolling_friction", "luding"}};
  CHECK_THAT(error_of(oblique_case(rl, {{"coeffRollingStiffness", 0.5}})),
             Catch::Contains("contact.coefficientRollingViscousDamping: required by dem.rolling_friction luding"));
  CHECK_THAT(error_of(oblique_case(rl, {{"coeffRollingStiffness", -1}, {"coefficientRollingViscousDamping", 0.3}})),
             Catch::Contains("contact.coeffRollingStiffness"));
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-luding"}, {"dt", 6.4e-7}, {"rolling_friction", "epsd2"}},
                                   {{"coeffRollingStiffness", 0.5}})),
             Catch::Contains("contact.coeffRollingStiffness: a property of LIGGGHTS rolling_friction luding"));
  CHECK_THAT(error_of(oblique_case(json(nullptr), {{"coefficientRollingViscousDamping", 0.5}})),
             Catch::Contains("contact.coefficientRollingViscousDamping: a property of LIGGGHTS"));
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-hysteresis"}, {"dt", 6.4e-7}, {"rolling_friction", "luding"}})),
             Catch::Contains("dem.rolling_friction: luding needs LIGGGHTS model luding"));
  // rolling_friction epsd reads coefficientRollingViscousDamping only.
  const json re = {{"code", "liggghts-luding"}, {"dt", 6.4e-7}, {"rolling_friction", "epsd"}};
  CHECK_THAT(error_of(oblique_case(re)),
             Catch::Contains("contact.coefficientRollingViscousDamping: required by dem.rolling_friction luding or epsd"));
  CHECK_THAT(error_of(oblique_case(re, {{"coefficientRollingViscousDamping", 0.3}, {"coeffRollingStiffness", 0.5}})),
             Catch::Contains("contact.coeffRollingStiffness: a property of LIGGGHTS rolling_friction luding"));
  CHECK(error_of(oblique_case(re, {{"coefficientRollingViscousDamping", 0.3}})).empty());
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-hysteresis"}, {"dt", 6.4e-7}, {"rolling_friction", "epsd"}})),
             Catch::Contains("dem.rolling_friction: epsd needs LIGGGHTS model luding"));
  CHECK_THAT(error_of(oblique_case({{"code", "liggghts-hysteresis-3.0.4"}, {"dt", 6.4e-7}})),
             Catch::Contains("impact.angle_deg: oblique replays of liggghts-hysteresis-3.0.4 are not done"));
  json two7 = oblique_case(kLuding);
  two7["conventions"] = {{"tangential_stiffness", "two_sevenths"}};
  CHECK_THAT(error_of(two7), Catch::Contains("conventions.tangential_stiffness: two_sevenths, but liggghts-luding "
                                             "takes kt = k1"));
  CHECK(error_of(oblique_case(kLuding)).empty());  // the plain oblique case is fine
}

TEST_CASE("oblique dem case: tan_luding's ratios and rolling reach the replay", "[dem][io][oblique]") {
  json dem = kLuding;
  dem["tangential"] = "tan_luding";
  dem["rolling_friction"] = "epsd2";
  const io::Case c = parsed(oblique_case(
      dem, {{"coeffFrictionStiffness", 0.4}, {"FrictionViscosity", 0.5}, {"FluidViscosity", 0.7},
            {"coefficientRollingFriction", 0.2}}));
  const dem::ObliqueLaw& o = c.solver.dem.oblique;
  CHECK(o.model == dem::TangentialModel::tan_luding);
  CHECK(o.stiffness_ratio == 0.4);
  CHECK(o.viscosity_ratio == 0.5);
  CHECK(o.dynamic_ratio == 0.7);
  CHECK(o.rolling == dem::RollingModel::epsd2);
  CHECK(o.mu_r == 0.2);
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
  CHECK(std::string(r.solver.method) == "dem:liggghts-luding");
  REQUIRE_FALSE(r.stuck);
  CHECK(std::isfinite(r.restitution_tangential));
  CHECK(std::isfinite(r.separation.restitution));
  // The export names the model and its ratios under their LIGGGHTS names.
  const std::string text = dem::export_text(io::export_input(c, "liggghts-luding"));
  CHECK_THAT(text, Catch::Contains("tangential tan_luding rolling_friction epsd2") &&
                       Catch::Contains("coeffFrictionStiffness peratomtypepair 1 0.4") &&
                       Catch::Contains("FluidViscosity peratomtypepair 1 0.7") &&
                       Catch::Contains("coefficientRollingFriction peratomtypepair 1 0.2"));
}

TEST_CASE("oblique dem case: rolling_friction luding's properties reach the replay and the export",
          "[dem][io][oblique]") {
  json dem = kLuding;
  dem["rolling_friction"] = "luding";
  const io::Case c = parsed(oblique_case(dem, {{"coefficientRollingFriction", 0.2}, {"coeffRollingStiffness", 0.5},
                                               {"coefficientRollingViscousDamping", 0.3}}));
  const dem::ObliqueLaw& o = c.solver.dem.oblique;
  CHECK(o.rolling == dem::RollingModel::luding);
  CHECK(o.roll_stiffness == 0.5);
  CHECK(o.roll_visc == 0.3);
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
  REQUIRE_FALSE(r.stuck);
  CHECK(std::isfinite(r.restitution_tangential));
  const std::string text = dem::export_text(io::export_input(c, "liggghts-luding"));
  CHECK_THAT(text, Catch::Contains("tangential history rolling_friction luding") &&
                       Catch::Contains("coeffRollingStiffness peratomtypepair 1 0.5") &&
                       Catch::Contains("coefficientRollingViscousDamping peratomtypepair 1 0.3"));
}
