// MercuryDPM's own regression numbers (docs/dialects.md "Verification"): PlasticForceUnitTest
// (Drivers/UnitTests/PlasticForceUnitTest.cpp, checked there at 1e-10) and the species helpers
// of HelperFunctionsUnitTest, reproduced by the mercurydpm dialect and its replay.
#include <catch2/catch.hpp>
#include <cmath>

#include "dem/damping.hpp"
#include "dem/replay.hpp"

using namespace luding::dem;

namespace {
// PlasticForceUnitTest: k1 = 100, kp = 500, kc = 100, φf = 0.05, γ = 0; R = 0.5, ρ = 6/π (m = 1);
// x = 1 and 2 (just touching), v = ±v_rel/2 with v_rel = χ δ* √(2 k1), δ* = 0.03125;
// dt = 2 computeTimeStep(1); 100 steps.
ReplaySetup plastic_force_test(double chi) {
  ReplaySetup s;
  s.law.code = Code::mercurydpm;
  s.law.k1 = 100;
  s.law.kp = 500;
  s.law.kc = 100;
  s.law.phi_f = 0.05;
  s.law.a12 = 0.5;  // 2R* = 2 (0.5 · 0.5)/(0.5 + 0.5)
  s.m1 = s.m2 = 1.0;
  s.r1 = s.r2 = 0.5;
  s.x1 = 1.0;
  s.dt = 2.0 * mercury_time_step(s.law.kp, 0.0, 1.0);
  s.v0 = chi * delta_star(s.law) * std::sqrt(2.0 * s.law.k1);
  return s;
}
}  // namespace

TEST_CASE("mercurydpm: PlasticForceUnitTest setup numbers (delta*, dt)", "[dem][mercury]") {
  const ReplaySetup s = plastic_force_test(1.0);
  CHECK(delta_star(s.law) == Approx(0.03125).epsilon(1e-15));
  CHECK(s.dt == Approx(0.00397383530631844).epsilon(1e-14));
}

TEST_CASE("mercurydpm: PlasticForceUnitTest left particle after 100 steps to 1e-12", "[dem][mercury]") {
  struct Row {
    double chi, v, x;
  };
  // PlasticForceUnitTest.cpp: the four (v, x) pairs of the left particle.
  const Row rows[] = {{0.34, -0.032721738352012, 0.995546292935715},
                      {0.69, -0.0138683231953154, 1.00695193269955},
                      {1.1, -0.0204655358555405, 1.00840467123501},
                      {1.37, -0.163049415300304, 0.969386085767181}};
  for (const Row& r : rows) {
    INFO("chi = " << r.chi);
    const Kinematics k = replay_steps(plastic_force_test(r.chi), 100);
    CHECK(std::fabs(k.v1 - r.v) <= 1e-12);
    CHECK(std::fabs(k.x1 - r.x) <= 1e-12);
    CHECK(k.v2 == Approx(-k.v1).margin(1e-15));  // equal masses: zero total momentum
  }
}

TEST_CASE("mercurydpm: HelperFunctionsUnitTest damping and time step (mass = 2 m*)", "[dem][mercury]") {
  // k = 2e5, γ = 25, mass = 1 → t_c = 0.004971179385062563, e = 0.883132984295725 (at 1e-10 there).
  const double tc = mercury_collision_time(2e5, 25.0, 1.0);
  CHECK(std::fabs(tc - 0.004971179385062563) <= 1e-15);
  CHECK(std::fabs(mercury_restitution(2e5, 25.0, 1.0) - 0.883132984295725) <= 1e-14);
  const MercuryStiffness k = mercury_from_collision_time(tc, 0.883132984295725, 1.0);
  CHECK(k.k1 == Approx(2e5).epsilon(1e-12));
  CHECK(k.kp == k.k1);  // the trap: setCollisionTimeAndRestitutionCoefficient overwrites kp
  CHECK(k.gamma == Approx(25.0).epsilon(1e-12));
  CHECK(mercury_time_step(2e5, 25.0, 1.0) == Approx(0.02 * tc).epsilon(1e-14));
  // setRestitutionCoefficient(e, 2m*) is eq. (10) with m*: γ for e of the helper test.
  CHECK(mercury_dissipation(0.883132984295725, 1.0, 2e5) == Approx(25.0).epsilon(1e-12));
  CHECK(mercury_dissipation(0.883132984295725, 1.0, 2e5) ==
        Approx(liggghts_gamma(0.883132984295725, 0.5, 2e5)).epsilon(1e-14));
}
