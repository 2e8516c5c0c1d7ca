// Energy accounting: the work integrals are extra ODE components, the rebound comes from the
// exit velocity, so impact = rebound + plastic + viscous + friction (+ energy_left when stuck)
// is a real check. Scale invariance: the scaled variables make the run identical in any units.
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinRel;

TEST_CASE("energy balance of every standard regime to 1e-9", "[energy]") {
  for (const Case& c : standard_cases()) {
    INFO(c.name);
    integrate::IntegrateReport rep;
    const model::CollisionResult r = integrate::collide_gsl(c.p, c.s, {}, rep);
    const model::Energy& e = r.energy;
    CHECK_THAT(e.impact, WithinRel(0.5 * c.s.pair.m_eff * c.s.approach_speed * c.s.approach_speed, 1e-15));
    const double out = e.rebound + e.plastic + e.viscous + e.friction + e.left;
    CHECK(std::fabs(out - e.impact) <= 1e-9 * e.impact);
    CHECK(e.left == rep.energy_left);
    CHECK(e.plastic >= -1e-12 * e.impact);  // the loop work of a closed (or captured) cycle
    CHECK(e.viscous >= -1e-12 * e.impact);
    CHECK(e.friction == 0.0);  // head-on: no tangential state at all
    if (r.stuck) {
      CHECK(e.rebound == 0.0);
      analytic::ExactReport xr;
      analytic::collide(c.p, c.s, {}, xr);  // the exact solver's energy left in the pair
      CHECK(std::fabs(rep.energy_left - xr.energy_left) <= 1e-9 * e.impact);
    } else {
      CHECK(rep.energy_left == 0.0);
      CHECK_THAT(e.rebound, WithinRel(0.5 * c.s.pair.m_eff * r.exit_velocity * r.exit_velocity, 1e-14));
    }
  }
}

TEST_CASE("scale invariance: the same dimensionless impact in other units", "[energy]") {
  // Units: length L, mass M, time τ. k ~ M/τ², γ ~ M/τ, f0 ~ M L/τ², v ~ L/τ.
  const double L = 1e-5, M = 1e-9, tau = 1e-3;
  for (const Case& c : standard_cases()) {
    if (c.p.viscous.on) continue;  // eq. (11) carries its own dimensional constants
    INFO(c.name);
    model::LawParams q = c.p;
    q.k1 *= M / (tau * tau);
    q.kp *= M / (tau * tau);
    q.kc *= M / (tau * tau);
    q.gamma_n *= M / tau;
    q.f0 *= M * L / (tau * tau);
    q.a12 *= L;
    q.delta_c *= L;
    model::Scene s = c.s;
    s.pair.m_eff *= M;
    s.pair.r_eff *= L;
    s.approach_speed *= L / tau;
    const model::CollisionResult a = integrate::collide_gsl(c.p, c.s);
    const model::CollisionResult b = integrate::collide_gsl(q, s);
    CHECK(a.stuck == b.stuck);
    CHECK(std::fabs(a.restitution - b.restitution) <= 1e-12);
    if (!a.stuck) CHECK_THAT(b.contact_time, WithinRel(a.contact_time * tau, 1e-12));
    CHECK_THAT(b.max_overlap, WithinRel(a.max_overlap * L, 1e-12));
    CHECK_THAT(b.energy.impact, WithinRel(a.energy.impact * M * L * L / (tau * tau), 1e-12));
    // The tolerances mean the same in any units (scaled variables): the same step sequence up to
    // a step-size decision that round-off tips the other way (limit_force: 27 vs 30 steps).
    CHECK(std::abs(long(b.solver.steps) - long(a.solver.steps)) <= 3 + 0.1 * double(a.solver.steps));
    CHECK(b.events.size() == a.events.size());
  }
}
