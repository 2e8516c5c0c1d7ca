// Points of the stress grid where rk8pd (the default GSL method) disagreed with the exact
// solver, each reduced to one scene with what was observed: regressions of the integrate/ fixes
// (docs/integrator.md "Failures found by the stress suite"). The exact solver is the reference
// here: it matches the closed forms of model.md §4 (and, damped, the elastic limit e of eq. 10)
// at every one of these points.
#include <catch2/catch.hpp>

#include <cmath>

#include "runner.hpp"

using namespace stress;

namespace {
Point point(double kp, double kc, double phi, double v0, double e, bool wall = true) {
  Point x;
  x.kp_ratio = kp;
  x.kc_ratio = kc;
  x.phi_f = phi;
  x.v0 = v0;
  x.e = e;
  x.g = wall ? sphere_wall() : sphere_sphere();
  return x;
}

void require_agree(const Point& x) {
  const model::LawParams p = law(x);
  const Run ex = run_limited(p, scene(x), "exact"), gs = run_limited(p, scene(x), "rk8pd");
  INFO("exact: " << (ex.ok ? "ok" : ex.error) << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
  REQUIRE(ex.ok);
  REQUIRE(gs.ok);
  CHECK(all_finite(gs.r));
  const Diff d = compare(p, gs.r, ex.r);
  CHECK(gs.r.stuck == ex.r.stuck);
  CHECK(d.e2 <= 1e-8);
  CHECK(d.max_overlap <= 1e-8);
  CHECK(d.contact_time <= 1e-8);
  CHECK(d.energy <= 1e-8);
}
}  // namespace

// A line that is elastic to round-off: kp/k1 = 1 + 1e-9 and v0 ≪ v* give k2 − k1 below one ulp
// of k1, so δ0 = δmin = 0 (kc = 0: the dent has zero width). The exact solver rebounds with the
// damped elastic e (eq. 10): e = 0.5 here. rk8pd switched to `free` at δ = 0, missed the contact
// opening (the guard starts at g = 0), integrated on at δ < 0 until t = 0.158 s, then reported
// stuck with an orbit and NaN force / energies. Fixed: a level guard on its level at a branch
// entry fires at once when the motion goes its way (integrate/loop_events.cpp passes_through).
TEST_CASE("degenerate dent (kc = 0, k2 = k1 to round-off), damped", "[collide]") {
  require_agree(point(1.0 + 1e-9, 0.0, 0.05, 1.0, 0.5));
}

// Same degenerate line, undamped: the exact solver gives e = 1 (closed form); rk8pd threw
// "collide_gsl: time limit of 1e7 periods hit on branch free".
TEST_CASE("degenerate dent (kc = 0, k2 = k1 to round-off), undamped", "[collide]") {
  require_agree(point(1.0 + 1e-9, 0.0, 1e-6, 1e-9, 1.0));
}

// With adhesion, δmin = 0 too: rk8pd entered the adhesive branch at δ = 0, missed the contact
// opening and ran away on the −kc δ spring: "GSL odeiv2_evolve_apply: failure (stepper rk8pd,
// t = 0.046 s on branch adhesive)". The exact solver: e = 1 (closed form e² = 1 − O(1e-15)).
TEST_CASE("degenerate line with adhesion (delta_min = 0 to round-off)", "[collide]") {
  require_agree(point(1.0 + 1e-9, 0.5, 0.05, 1.0, 1.0));
}

// Capture decided when the motion enters the kp line at δ* (damped elastic core that cannot
// reach δmin* again), before the compression peak. The exact solver reports the peak of the
// captured motion, max_overlap = 1.8785e-3 m; rk8pd reported δ* = 1.6667e-3 m, where it stopped —
// but δ' > 0 there, so the overlap still grows (max_force was low by the same token). Fixed: the
// branch is integrated on to its turning point for the maxima (integrate/loop.cpp observe_to_turn).
TEST_CASE("capture decided before the compression peak: max_overlap", "[collide]") {
  require_agree(point(5.0, 1e3, 1.0, 30.0, 0.5, false));
}

// Fit study (tools/bench/fit_study.py, seeds 44 and 106): the optimizer evaluated the truth's
// kc = 0 line with f0 = −2^−59 N (below the CLI's eps limit on |f0| / (v √(m* k1)), which fit
// trial points do not pass through) at the 3 m/s restitution target, damped (e = 0.359, eq. 10).
// After the line reaches δ0 the pair moves out through the dent, where x' = v∞ + (v0 − v∞)
// e^{−2ηt} (v∞ = f/(2η) > 0) turns back in. Shape::next_zero formed the slow amplitude
// a0 + 2η v0 = f as (f − η v0) + η v0, which rounded to 0 (f ≪ ulp(η v0)): no turn, and the
// exact solver threw "unbounded motion on branch free crosses no guard". rk8pd is the
// independent route (engine default tolerances); both must agree to 1e-8.
TEST_CASE("damped dent with a tiny pull-off turns back (fit study seeds 44 and 106)", "[collide]") {
  model::LawParams p;
  p.k1 = 1835.0083552202966;
  p.kp = 6914.4653073047675;
  p.phi_f = 0.087554695196802951;
  p.f0 = -0x1p-59;
  p.a12 = 1e-3;
  model::Scene s;
  s.pair = {0.5 * sphere_mass(1e-3), 0.5e-3};  // two glass beads R = 1 mm: m*, R*
  p.gamma_n = 0.054376595381520149;            // e = 0.35888 by eq. (10), as the fit evaluated it
  s.approach_speed = 3.0;
  const Run ex = run_limited(p, s, "exact"), gs = run_limited(p, s, "rk8pd");
  INFO("exact: " << (ex.ok ? "ok" : ex.error) << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
  REQUIRE(ex.ok);
  REQUIRE(gs.ok);
  const Diff d = compare(p, gs.r, ex.r);
  INFO("stuck " << ex.r.stuck << " / " << gs.r.stuck << "; rest " << ex.r.rest_overlap << " / " << gs.r.rest_overlap
                << " m");
  CHECK(d.same_outcome);
  CHECK(d.e2 <= 1e-8);
  CHECK(d.max_overlap <= 1e-8);
  CHECK(d.contact_time <= 1e-8);
  CHECK(d.energy <= 1e-8);
  CHECK(rel(gs.r.rest_overlap, ex.r.rest_overlap) <= 1e-8);  // captured: rests at δ0 − f0/k2
}
