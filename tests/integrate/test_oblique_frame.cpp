// The oblique outcome of the fixed_normal GSL engine in the experimenters' frame (issue 22,
// model/oblique.hpp frame_outcome): the rebound angle of the centres, the separation frame (the
// first contact's: the normal never turns) and the sliding limit's closed form
// (analytic/closed_forms.hpp e_t_sliding, rebound_angle_sliding_deg).
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic/closed_forms.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Solid sphere (m = 1, R = 0.25) on a wall: m* = m, I = 2/5 m R², m*/m_t = 1 + m* R²/I = 7/2.
constexpr double kMassRatio = 3.5;
model::Scene sphere_on_wall(double v0, double angle, double mu, double kt = 100.0) {
  model::Scene s = scene(v0);
  s.angle_deg = angle;
  s.tangential.m_t = 1.0 / kMassRatio;
  s.tangential.lever_i = 1.0 / (0.4 * 0.25);  // R/I
  s.tangential.k_t = kt;
  s.tangential.mu = mu;
  return s;
}
}  // namespace

TEST_CASE("sliding throughout: e_t = -1 + (1 + m* R^2/I) mu (1 + e_n) cot(theta)", "[oblique][frame]") {
  // kc = f0 = 0, γ_t = 0: F_t = −μ F_n at every instant of the contact (it slides: u keeps its
  // sign), so the tangential impulse is μ times the normal one exactly; the engine's only error is
  // its integration of ∫ F_n dt (rel_tol 1e-10 on scaled variables): 1e-9 is that with margin.
  // e_n is the engine's own (the normal motion does not see the tangential one).
  for (double angle : {30.0, 45.0, 60.0, 75.0}) {
    for (double mu : {0.01, 0.05}) {
      INFO("angle " << angle << " mu " << mu);
      const model::CollisionResult r = integrate::collide_gsl(table(0), sphere_on_wall(0.1, angle, mu));
      const double en = r.restitution;
      REQUIRE(analytic::closed::e_t_sliding(kMassRatio, mu, en, angle) < 1.0);  // never sticks
      CHECK_THAT(r.restitution_tangential, WithinAbs(analytic::closed::e_t_sliding(kMassRatio, mu, en, angle), 1e-9));
      CHECK_THAT(r.rebound_angle_deg, WithinAbs(analytic::closed::rebound_angle_sliding_deg(mu, en, angle), 1e-7));
      // fixed_normal: the separation frame is the first contact's.
      CHECK(r.normal_turn_deg == 0.0);
      CHECK(r.separation.restitution == en);
      CHECK_THAT(r.separation.restitution_tangential, WithinRel(r.restitution_tangential, 1e-12));
      CHECK(r.separation.rebound_angle_deg == r.rebound_angle_deg);
    }
  }
}

TEST_CASE("rebound angle of a sticking contact: the centres keep m_t/m* of the tangential change",
          "[oblique][frame]") {
  // μ = ∞: u_out = −e_t u_in, and the centres' tangential velocity changes by J/m* with
  // J = m_t (u_out − u_in): g_out·t = u_in (1 − (1 + e_t) m_t/m*), g_out·n = −e_n v0.
  const double v0 = 0.1, angle = 30.0, u_in = v0 * std::tan(angle * M_PI / 180.0);
  const model::CollisionResult r = integrate::collide_gsl(table(0), sphere_on_wall(v0, angle, INFINITY));
  const double gt = u_in * (1.0 - (1.0 + r.restitution_tangential) / kMassRatio);
  CHECK_THAT(r.rebound_angle_deg, WithinAbs(std::atan2(gt, r.restitution * v0) * 180.0 / M_PI, 1e-12));
  CHECK_THAT(r.separation.restitution_tangential, WithinRel(r.restitution_tangential, 1e-12));
}

TEST_CASE("head-on and captured runs have no rebound angle", "[oblique][frame]") {
  const model::CollisionResult h = integrate::collide_gsl(table(0), scene(0.1));
  CHECK(std::isnan(h.rebound_angle_deg));
  CHECK(std::isnan(h.separation.restitution));
  CHECK(std::isnan(h.normal_turn_deg));
  // kc = 100 at v0 = 0.25: captured on an orbit (tests/integrate/cases.hpp "kc sticking orbit").
  const model::CollisionResult s = integrate::collide_gsl(table(100), sphere_on_wall(0.25, 30, 0.3));
  REQUIRE(s.stuck);
  CHECK(std::isnan(s.rebound_angle_deg));
  CHECK(std::isnan(s.separation.restitution_tangential));
}
