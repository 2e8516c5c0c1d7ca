// Oblique `dem` cases for the leapfrog codes (io/dem.cpp, engine/replay.cpp's dispatch): what is
// refused with its key, and that a case reaches the oblique replay with its tangential spring.
#include <catch2/catch.hpp>

#include "dem/exports.hpp"
#include "engine/collide.hpp"
#include "engine/replay.hpp"
#include "engine/replay_oblique_leapfrog.hpp"
#include "dem_case.hpp"

using namespace luding;
using nlohmann::json;

using namespace dem_case;  // parsed, error_of, exported

namespace {
json oblique_case(const char* code, double angle) {
  return {{"bodies", {{{"radius", 0.001}, {"density", 2500}}, {{"radius", 0.001}, {"density", 2500}}}},
          {"contact",
           {{"elasticStiffness", 1e4},
            {"coefficientMaxElasticStiffness", 5},
            {"coefficientAdhesionStiffness", 0.2},
            {"coefficientPlasticityDepth", 0.05},
            {"coefficientRestitution", 0.8},
            {"coefficientFriction", 0.3}}},
          {"impact", {{"velocity", 1.0}, {"angle_deg", angle}}},
          {"dem", {{"code", code}, {"dt", 6.4e-7}}}};
}
}  // namespace

TEST_CASE("oblique dem case: yade and woo accepted, their refusals name the key", "[dem][io][oblique]") {
  CHECK(error_of(oblique_case("yade", 45)).empty());
  CHECK(error_of(oblique_case("woo", 80)).empty());
  json td = oblique_case("yade", 30);
  td["contact"]["tangential_damping"] = "off";
  CHECK_THAT(error_of(td), Catch::Contains("contact.tangential_damping") && Catch::Contains("G0 = gamma_n"));
  td["contact"]["coefficientRestitution"] = 1.0;  // γn = 0: Yade's G0 = 0 shears with none either
  CHECK(error_of(td).empty());
  json roll = oblique_case("yade", 0);
  roll["contact"]["coefficientRollingFriction"] = 0.1;
  CHECK_THAT(error_of(roll), Catch::Contains("contact.coefficientRollingFriction"));
}

TEST_CASE("oblique dem case: collide runs the code's oblique replay with the case's k_t", "[dem][io][oblique]") {
  for (const char* code : {"yade", "woo"}) {
    for (const char* kt : {"k1", "two_sevenths"}) {
      json j = oblique_case(code, 45);
      j["conventions"] = {{"tangential_stiffness", kt}};
      const io::Case c = parsed(j);
      const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
      const dem::LeapfrogSetup o = engine::leapfrog_setup(engine::dem_setup(c.law, c.scene, c.solver.dem), c.scene);
      INFO(code << " " << kt);
      CHECK(o.k_t == (std::string(kt) == "k1" ? 1e4 : 2.0 / 7.0 * 1e4));
      CHECK(o.tan_phi == 0.3);
      CHECK(std::string(r.solver.method) == std::string("dem:") + code);
      CHECK(r.restitution == engine::replay_oblique_leapfrog(o).restitution);
      CHECK(std::isfinite(r.restitution_tangential));
      // The export carries the same spring: Yade's ks, Woo's ktDivKn = k_t/kp.
      const std::string text = dem::export_text(io::export_input(c, code));
      const bool yade = std::string(code) == "yade";
      INFO(text);
      CHECK(exported(text, yade ? "ks=" : "ktDivKn=") == Approx(yade ? o.k_t : o.k_t / 5e4).epsilon(1e-15));
    }
  }
}

TEST_CASE("oblique dem case: phase average is the mean over the start offsets", "[dem][io][oblique]") {
  for (const char* code : {"yade", "woo"}) {
    json j = oblique_case(code, 60);
    j["dem"]["phase"] = "average";
    j["dem"]["phases"] = 4;
    const io::Case c = parsed(j);
    const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
    const dem::LeapfrogSetup o = engine::leapfrog_setup(engine::dem_setup(c.law, c.scene, c.solver.dem), c.scene);
    double e_n = 0.0, e_t = 0.0, lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 4; ++k) {
      dem::LeapfrogSetup ok = o;
      ok.s.start_gap = (k / 4.0) * o.s.v0 * o.s.dt;
      const model::CollisionResult rk = engine::replay_oblique_leapfrog(ok);
      e_n += rk.restitution / 4.0;
      e_t += rk.restitution_tangential / 4.0;
      lo = std::fmin(lo, rk.restitution);
      hi = std::fmax(hi, rk.restitution);
    }
    INFO(code);
    CHECK(r.phases.count == 4);
    CHECK(r.restitution == Approx(e_n).epsilon(1e-14));
    CHECK(r.restitution_tangential == Approx(e_t).epsilon(1e-14));
    CHECK(r.phases.min == lo);
    CHECK(r.phases.max == hi);
    CHECK(hi > lo);  // the start phase matters at a finite step
  }
}
