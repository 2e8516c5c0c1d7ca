// Woo's rolling resistance from a case (io/dem_oblique.cpp resolve_woo_rolling,
// engine::leapfrog_setup, the Woo export): contact.coefficientRollingFriction is LudingMat statR,
// dem.krDivKn / dem.viscR its spring and viscosity (Woo's defaults 0.2 and 0.1 N m s,
// Luding.hpp:16,18, when not given). The rolling impulse law is the one of test_oblique_woo.cpp:
// with kr = 0 and a viscous trial far beyond the limit, every step after the creation step
// brakes the spin by statR fn a12 dt (Luding.cpp:215, dynDivStat = 1), so I Δω = statR a12 J_n.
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
json woo_case(double angle, double mu_r) {
  return {{"bodies", {{{"radius", 0.001}, {"density", 2500}}, {{"wall", true}}}},
          {"contact",
           {{"elasticStiffness", 1e4},
            {"coefficientMaxElasticStiffness", 5},
            {"coefficientAdhesionStiffness", 0},
            {"coefficientPlasticityDepth", 0.05},
            {"coefficientRestitution", 0.8},
            {"coefficientFriction", 0.3},
            {"coefficientRollingFriction", mu_r}}},
          {"impact", {{"velocity", 1.0}, {"angle_deg", angle}}},
          {"dem", {{"code", "woo"}, {"dt", 6.4e-7}}}};
}

dem::LeapfrogSetup setup_of(const io::Case& c) {
  return engine::leapfrog_setup(engine::dem_setup(c.law, c.scene, c.solver.dem), c.scene, c.solver.dem.oblique);
}
}  // namespace

TEST_CASE("woo rolling from a case: statR = mu_r, Woo's defaults, the export carries them", "[dem][io][oblique]") {
  const io::Case c = parsed(woo_case(45, 0.05));
  const dem::LeapfrogSetup o = setup_of(c);
  CHECK(o.stat_r == 0.05);
  CHECK(o.k_r == o.s.law.kp * 0.2 * o.s.law.a12);  // Cp2_LudingMat_LudingPhys: k2hat krDivKn a12
  CHECK(o.visc_r == 0.1);
  const std::string text = dem::export_text(io::export_input(c, "woo"));
  INFO(text);
  CHECK(exported(text, "statR=") == 0.05);
  CHECK(exported(text, "krDivKn=") == 0.2);
  CHECK(exported(text, "viscR=") == 0.1);
  // μ_r = 0: rolling off, the export as before.
  const io::Case off = parsed(woo_case(45, 0.0));
  CHECK(setup_of(off).stat_r == 0.0);
  CHECK(setup_of(off).k_r == 0.0);
  CHECK_THAT(dem::export_text(io::export_input(off, "woo")), Catch::Contains("krDivKn=0., statR=0., viscR=0."));
  // Across codes μ_r is not carried into another code's rolling model: LIGGGHTS without a rolling
  // model says so; a LIGGGHTS epsd2 case's μ_r is not Woo's statR.
  CHECK_THAT(dem::export_text(io::export_input(c, "liggghts-luding")),
             Catch::Contains("coefficientRollingFriction 0.05 (Woo statR) is not exported"));
  json lg = woo_case(45, 0.05);
  lg["dem"] = {{"code", "liggghts-luding"}, {"dt", 6.4e-7}, {"rolling_friction", "epsd2"}};
  const std::string to_woo = dem::export_text(io::export_input(parsed(lg), "woo"));
  CHECK_THAT(to_woo, Catch::Contains("statR=0.,") && Catch::Contains("not Woo's: statR = 0"));
  // The Woo keys elsewhere, and out of range, name the key.
  json y = woo_case(45, 0.0);
  y["dem"]["code"] = "yade";
  y["dem"]["viscR"] = 0.1;
  CHECK_THAT(error_of(y), Catch::Contains("dem.viscR") && Catch::Contains("only for dem.code woo"));
  json neg = woo_case(45, 0.05);
  neg["dem"]["krDivKn"] = -1;
  CHECK_THAT(error_of(neg), Catch::Contains("dem.krDivKn"));
  json ly = woo_case(45, 0.05);
  ly["dem"]["code"] = "yade";
  CHECK_THAT(error_of(ly), Catch::Contains("contact.coefficientRollingFriction"));
}

TEST_CASE("woo rolling from a case: mu_r changes the spin and brakes it by statR a12 J_n", "[dem][io][oblique]") {
  json j = woo_case(45, 0.05);
  j["dem"]["krDivKn"] = 0.0;
  j["dem"]["viscR"] = 1e3;  // N m s: the viscous trial torque is far beyond statR fn a12
  const io::Case c = parsed(j), off = parsed(woo_case(45, 0.0));
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver),
                               r0 = engine::collide(off.law, off.scene, off.solver);
  INFO("spin with mu_r " << r.spin_out_i << " without " << r0.spin_out_i);
  CHECK(r0.spin_out_i > 0.0);  // friction at 45 deg spins the sphere up
  CHECK(r.spin_out_i < r0.spin_out_i);
  CHECK(r.restitution == r0.restitution);  // the rolling torque does not act on the normal motion
  // The impulse law on the case's setup, head-on with a spin: tan φ = 0 leaves only the torque.
  dem::LeapfrogSetup o = setup_of(c);
  o.angle_deg = 0.0;
  o.tan_phi = 0.0;
  o.spin1 = 200.0;
  const dem::Planar in = engine::oblique_steps(o, 0);
  const model::CollisionResult h = engine::replay_oblique_leapfrog(o);
  const dem::Planar out = engine::oblique_steps(o, h.solver.steps);
  const double jn = o.s.m1 * (in.v1.x - out.v1.x), first = o.s.law.k1 * o.s.v0 * o.s.dt * o.s.dt;
  CHECK(o.inertia1 * (in.w1 - out.w1) == Approx(0.05 * o.s.law.a12 * (jn - first)).epsilon(1e-12));
  CHECK(h.spin_out_i == Approx(out.w1).epsilon(1e-15));
}
