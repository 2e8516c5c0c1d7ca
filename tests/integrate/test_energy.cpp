// Energy accounting: the viscous (and friction) work is integrated as ODE components, the plastic
// work is ∫ f_hys dδ in closed form per branch, the rebound comes from the exit velocity, so
// impact = rebound + plastic + viscous + friction (+ energy_left when stuck) is a real check.
// Scale invariance: the scaled variables make the run identical in any units.
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"
#include "model/law.hpp"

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

// limitForce (docs/integrator.md §6): past the point where F_n = f_hys + γ δ' reaches 0 on the way
// out, F_n is clipped to 0 while the law's f_hys = k2 (δ − δ0) is still positive down to δ0.
// This engine counts that f_hys in `plastic` (its spring gives back ½ k2 (δ_clip − δ0)², eq. 5)
// and the clip, which swallows it, in `viscous`; the exact solver takes f_hys = 0 on the clipped
// stretch. So the two accounts differ by exactly that elastic energy at the clip, read off the
// exact solver's events, and agree on everything else.
TEST_CASE("limitForce: plastic and viscous against the exact solver and the law's loop", "[energy][exact]") {
  // plastic = ∫ f_hys dδ of the law (eq. 5), which the clip of F_n does not change: loading to
  // δmax, then the k2 line down to δ0 (the clipped stretch included) = ½ k1 δmax² − ½ k2 (δmax − δ0)².
  model::LawParams p = table(0);
  p.gamma_n = 3;
  p.conv.limit_force = true;
  for (double v0 : {0.05, 0.1, 0.2}) {  // below v* = 0.3125: the clip is on the k2 line
    INFO("v0 = " << v0);
    const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
    const model::CollisionResult x = analytic::collide(p, scene(v0));
    double clip = NAN;  // δ where F_n reaches 0: the branch change onto the (clipped) dent
    for (const model::Event& e : x.events)
      if (e.kind == model::EventKind::branch_change && e.branch == model::Branch::free) clip = e.overlap;
    REQUIRE(std::isfinite(clip));
    const double dmax = x.max_overlap;
    const model::Line l = model::unloading_line(p, dmax);
    REQUIRE(clip > l.delta0);  // damped: F_n = 0 is reached before f_hys = 0
    const double e = x.energy.impact;
    const double spring = 0.5 * l.k2 * (clip - l.delta0) * (clip - l.delta0);
    CHECK(spring > 1e-3 * e);  // the clipped stretch matters to the split
    const double loop = 0.5 * p.k1 * dmax * dmax - 0.5 * l.k2 * (dmax - l.delta0) * (dmax - l.delta0);
    CHECK(std::fabs(x.energy.plastic - loop) <= 1e-12 * e);
    CHECK(std::fabs(r.energy.plastic - x.energy.plastic) <= 1e-9 * e);
    CHECK(std::fabs(r.energy.viscous - x.energy.viscous) <= 1e-9 * e);
    CHECK(std::fabs(r.energy.rebound - x.energy.rebound) <= 1e-9 * e);
  }
}
