// The `dem` section (docs/cli.md "dem"): validation with named keys, per-code geometry, and the
// replay's convergence to the continuum answer of the exact solver as dt → 0.
#include <catch2/catch.hpp>

#include "dem_case.hpp"

using namespace luding;
using nlohmann::json;

using namespace dem_case;  // parsed, error_of, exported

namespace {
json base_case(const json& dem) {
  return {{"bodies", {{{"radius", 0.001}, {"density", 2500}}, {{"radius", 0.001}, {"density", 2500}}}},
          {"contact",
           {{"elasticStiffness", 1e4},
            {"coefficientMaxElasticStiffness", 5},
            {"coefficientAdhesionStiffness", 0.5},
            {"coefficientPlasticityDepth", 0.05},
            {"coefficientRestitution", 0.8}}},
          {"impact", {{"velocity", 1.0}}},
          {"dem", dem}};
}
}  // namespace

TEST_CASE("dem section: errors name the key and the value", "[dem][io]") {
  CHECK_THAT(error_of(base_case({{"code", "liggghts-ludin"}, {"dt", 1e-6}})),
             Catch::Contains("dem.code") && Catch::Contains("did you mean \"liggghts-luding\""));
  CHECK_THAT(error_of(base_case({{"code", "yade"}})), Catch::Contains("dem.dt: missing"));
  CHECK_THAT(error_of(base_case({{"code", "yade"}, {"dt", 1e-6}, {"steps_per_period", 50}})),
             Catch::Contains("dem.steps_per_period: given twice"));
  CHECK_THAT(error_of(base_case({{"code", "yade"}, {"dt", 1e-6}, {"adhesive_reset", "consistent"}})),
             Catch::Contains("dem.adhesive_reset: only for aspherix"));
  CHECK_THAT(error_of(base_case({{"code", "woo"}, {"dt", 1e-6}, {"limit_force", "on"}})),
             Catch::Contains("dem.limit_force"));
  CHECK_THAT(error_of(base_case({{"code", "yade"}, {"dt", 1e-6}, {"phases", 8}})),
             Catch::Contains("dem.phases: only with"));
  CHECK_THAT(error_of(base_case({{"code", "yade"}, {"dt", -1e-6}})), Catch::Contains("dem.dt"));
  CHECK_THAT(error_of(base_case({{"code", "yade"}, {"dt", 1e-6}, {"step", 1}})), Catch::Contains("step"));
  json f0 = base_case({{"code", "mercurydpm"}, {"dt", 1e-6}});
  f0["contact"]["pullOffForce"] = -1e-3;
  CHECK_THAT(error_of(f0), Catch::Contains("contact.pullOffForce: mercurydpm has no pull-off force"));
  CHECK(error_of(base_case({{"code", "aspherix"}, {"steps_per_period", 50}, {"adhesive_reset", "fixed_k2"}})).empty());
}

TEST_CASE("dem section: wall geometry per code (Yade delta* = 0, Woo a12 = R, others 2R)", "[dem][io]") {
  for (const char* code : {"yade", "woo", "liggghts-luding"}) {
    json j = base_case({{"code", code}, {"dt", 1e-7}});
    j["bodies"][1] = {{"wall", true}};
    const io::Case c = io::parse_case(j, io::Needs{.mass = true, .impact = true});
    const dem::Params p = io::dem_params(c);
    const double expect = std::string(code) == "yade" ? 0.0 : std::string(code) == "woo" ? 0.001 : 0.002;
    CHECK(p.a12 == expect);
  }
}

TEST_CASE("dem replay converges to the continuum (exact solver) as dt -> 0", "[dem][io]") {
  // liggghts-hysteresis: kp line (iii) and the consistent reset, the continuum's default conventions.
  double prev = 1.0;
  for (double n : {50.0, 500.0, 5000.0}) {
    const io::Case c = io::parse_case(base_case({{"code", "liggghts-hysteresis"}, {"steps_per_period", n}}),
                                      io::Needs{.mass = true, .impact = true});
    const json j = io::dem_collision_json(c);
    const double diff = std::fabs(j["difference"]["restitution"].get<double>());
    INFO("N = " << n << " difference " << diff);
    CHECK(diff < prev);
    prev = diff;
  }
  CHECK(prev < 1e-4);
}
