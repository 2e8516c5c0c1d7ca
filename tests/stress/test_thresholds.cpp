// Stress at the places where the dynamics is ill-conditioned (numerics.md "Conditioning near
// the thresholds"): impacts just below / above the sticking onset v_s1 and the re-bounce v_r2
// (model.md §4 closed forms), grazing orbits whose lower turning point touches δmin, and
// chattering captures in the f0 well (many re-contacts). Every run: finished within 1 s CPU,
// finite, exact = closed form, rk8pd = exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "model/law.hpp"
#include "runner.hpp"

using namespace stress;

namespace {
Point base(double kp, double kc, bool wall = true) {
  Point x;
  x.kp_ratio = kp;
  x.kc_ratio = kc;
  x.phi_f = 0.05;
  x.e = 1.0;
  x.g = wall ? sphere_wall() : sphere_sphere();
  return x;
}

struct Worst {
  double e2_exact = 0, e2_gsl = 0, tc = 0;
};

// One impact at v0 = v_c (1 + offset); `stuck_above`: sticking for v0 > v_c (v_s1) or below (v_r2).
void near_threshold(Point x, double v_c, double offset, bool stuck_above, Worst& w) {
  x.v0 = v_c * (1.0 + offset);
  const model::LawParams p = law(x);
  const model::Scene s = scene(x);
  const Run ex = run_limited(p, s, "exact"), gs = run_limited(p, s, "rk8pd");
  INFO("kp/k1 " << x.kp_ratio << " kc/k1 " << x.kc_ratio << " v0 = v_c (1 + " << offset << "), v_c = " << v_c);
  INFO("exact: " << (ex.ok ? "ok" : ex.error) << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
  REQUIRE(ex.ok);
  REQUIRE(gs.ok);
  CHECK(all_finite(ex.r));
  CHECK(all_finite(gs.r));
  const double e2 = std::fmax(e2_closed(p, s.pair.m_eff, x.v0), 0.0);
  const double e2x = ex.r.restitution * ex.r.restitution, e2g = gs.r.restitution * gs.r.restitution;
  // e² is well conditioned (∝ |v − v_c|): 1e-12 for the exact solver, 1e-9 for rk8pd at 1e-10.
  CHECK(std::fabs(e2x - e2) <= 1e-12);
  CHECK(std::fabs(e2g - e2x) <= 1e-9);
  w.e2_exact = std::fmax(w.e2_exact, std::fabs(e2x - e2));
  w.e2_gsl = std::fmax(w.e2_gsl, std::fabs(e2g - e2x));
  // The stuck flag is decided exactly (trap_on_line, rel_tol 1e-12) where |offset| ≥ 1e-8; closer,
  // e² < 1e-8 and either answer is within the rounding of k2(v0) (documented, not checked).
  if (std::fabs(offset) >= 1e-8) {
    const bool stuck = stuck_above ? offset > 0 : offset < 0;
    CHECK(ex.r.stuck == stuck);
    CHECK(gs.r.stuck == stuck);
  }
  // Contact time grows like log|v − v_c| (the exit creeps along the adhesive branch), so its
  // relative condition number is ~1/|offset|: an error of ~1e-13 in the state (rk8pd at
  // rel_tol 1e-10) becomes 1e-13/|offset| in t_c. Measured ≤ 2e-13/|offset| (4e-2 at 1e-12).
  if (!ex.r.stuck && !gs.r.stuck) {
    const double tc = rel(gs.r.contact_time, ex.r.contact_time);
    CHECK(tc <= 1e-9 + 1e-12 / std::fabs(offset));
    w.tc = std::fmax(w.tc, tc * std::fabs(offset));
  }
}

const double kOffsets[] = {-1e-2, -1e-4, -1e-6, -1e-8, -1e-10, -1e-12, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2};
}  // namespace

TEST_CASE("impacts at the sticking onset v_s1 (model.md section 4)", "[collide][threshold]") {
  Worst w;
  // v_s1 = v* k1 (k1 + kc)/(kc (kp − k1)): 0.5 v* (kp/k1 = 5, kc/k1 = 1), 0.55 v* (3, 10, pair),
  // 1.0e-6 v* (1e6, 1e3).
  for (const Point& x : {base(5, 1), base(3, 10, false), base(1e6, 1e3)}) {
    const model::LawParams p = law(x);
    const double vs1 = v_stick(p, x.g.pair.m_eff);
    REQUIRE(vs1 < v_star(p, x.g.pair.m_eff));
    for (double off : kOffsets) near_threshold(x, vs1, off, true, w);
  }
  std::printf("stress v_s1: worst |e2 exact - closed| %.2e, |e2 rk8pd - exact| %.2e, contact time x |offset| %.2e\n",
              w.e2_exact, w.e2_gsl, w.tc);
}

TEST_CASE("impacts at the re-bounce v_r2 above v* (kp_line, model.md section 4)", "[collide][threshold]") {
  Worst w;
  // v_r2 = v* √[(1 − k1/kp) + kc (kp − k1)²/(k1 kp (kp + kc))] = 1.1547 v* for kp/k1 = 5, kc/k1 = 1.
  for (const Point& x : {base(5, 1), base(5, 3, false)}) {
    const model::LawParams p = law(x);
    const double vr2 = v_rebound(p, x.g.pair.m_eff);
    REQUIRE(vr2 > v_star(p, x.g.pair.m_eff));
    for (double off : kOffsets) near_threshold(x, vr2, off, false, w);
  }
  std::printf("stress v_r2: worst |e2 exact - closed| %.2e, |e2 rk8pd - exact| %.2e, contact time x |offset| %.2e\n",
              w.e2_exact, w.e2_gsl, w.tc);
}

namespace {
// Undamped capture orbit (f0 = 0, v0 ≤ v*): on the first line [δmax (1 − 2 k1/k2), δmax] when its
// lower turning point stays above δmin (numerics.md capture 1); else down the adhesive branch to
// δ_turn, δ_turn² = δmin² − m v_min²/kc (energy with the −kc δ spring), then on the reset line
// through (δ_turn, −kc δ_turn): [δ_turn, 2 δ0' − δ_turn] (capture 2).
std::pair<double, double> orbit_closed(const model::LawParams& p, double m, double v0) {
  const double dmax = v0 / std::sqrt(p.k1 / m);  // §4: δmax = v0/ω1
  const model::Line l = model::unloading_line(p, dmax);
  const double dmin = model::delta_min(p, l), low1 = 2.0 * l.delta0 - dmax;
  if (low1 >= dmin) return {low1, dmax};
  const double v2 = l.k2 / m * ((dmax - l.delta0) * (dmax - l.delta0) - (dmin - l.delta0) * (dmin - l.delta0));
  const double turn = std::sqrt(dmin * dmin - m * v2 / p.kc);
  const model::Line reset = model::unloading_line(p, model::consistent_reset(p, turn));
  return {turn, 2.0 * reset.delta0 - turn};
}
}  // namespace

TEST_CASE("grazing orbits: the lower turning point touches delta_min", "[collide][threshold]") {
  // kp/k1 = 5, kc/k1 = 3: the k2 line's lower turning point δmax (1 − 2k1/k2) meets δmin at
  // k2 = 2 k1 kc/(kc − k1) = 3 k1 (numerics.md capture 1), i.e. v_g = v* (3 − 1)/(5 − 1) = v*/2.
  // Both sides stick (e² < 0 once k2 ≥ 2k1 + k1²/kc); the orbit changes shape continuously.
  const Point x0 = base(5, 3);
  const model::LawParams p = law(x0);
  const double m = x0.g.pair.m_eff, vg = 0.5 * v_star(p, m);
  double worst = 0.0;
  for (double off : kOffsets) {
    Point x = x0;
    x.v0 = vg * (1.0 + off);
    const Run ex = run_limited(p, scene(x), "exact"), gs = run_limited(p, scene(x), "rk8pd");
    INFO("v0 = v_g (1 + " << off << "); exact: " << (ex.ok ? "ok" : ex.error)
                          << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
    REQUIRE(ex.ok);
    REQUIRE(gs.ok);
    const auto [lo, hi] = orbit_closed(p, m, x.v0);
    const double dmax = ex.r.max_overlap;
    for (const Run* r : {&ex, &gs}) {
      CHECK(r->r.stuck);
      CHECK(r->r.orbit);
      CHECK(std::fabs(r->r.orbit_low - lo) <= 1e-9 * dmax);
      CHECK(std::fabs(r->r.orbit_high - hi) <= 1e-9 * dmax);
      worst = std::fmax(worst, std::fmax(std::fabs(r->r.orbit_low - lo), std::fabs(r->r.orbit_high - hi)) / dmax);
    }
  }
  std::printf("stress grazing orbits: worst |orbit - closed form| / dmax = %.2e\n", worst);
}

TEST_CASE("chattering: weakly damped captures in the f0 well", "[collide][chatter]") {
  // f0 = −0.2 k1 δc pulls a slow pair in; each re-contact is a fresh loading (history cleared at
  // δ ≤ 0) with a small plastic loss, until the pair rests on a line (damped): ~20 events.
  for (double e : {0.9, 0.99, 0.999})
    for (double kc : {0.0, 0.5})
      for (bool wall : {true, false}) {
        Point x = base(5, kc, wall);
        x.f0 = true;
        x.e = e;
        x.v0 = 0.01;
        const model::LawParams p = law(x);
        const Run ex = run_limited(p, scene(x), "exact"), gs = run_limited(p, scene(x), "rk8pd");
        INFO("e " << e << " kc/k1 " << kc << (wall ? " wall" : " pair") << "; exact: " << (ex.ok ? "ok" : ex.error)
                  << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
        REQUIRE(ex.ok);
        REQUIRE(gs.ok);
        CHECK(ex.r.stuck);
        CHECK(gs.r.stuck);
        CHECK(std::fabs(gs.r.rest_overlap - ex.r.rest_overlap) <= 1e-9 * ex.r.max_overlap);
        CHECK(gs.events == ex.events);
        CHECK(compare(p, gs.r, ex.r).energy <= 1e-8);
      }
}

// Regression (was a finding in integrate/): an undamped pair captured by f0 with hundreds of
// re-contacts. The exact solver decides the orbit after 1248 events; rk8pd aborted with "GSL
// odeiv2_evolve_apply: failure (stepper rk8pd, t = 0.005579 s on branch unloading)": the viscous
// work rate was integrated as the difference F − f_hys − f_cons of O(F) terms, whose rounding
// noise (undamped: the rate is 0) no step could bring under abs_tol. Now the damping force itself.
TEST_CASE("chattering: undamped f0 capture with many re-contacts", "[collide][chatter]") {
  Point x = base(1.1, 0.0, false);
  x.f0 = true;
  x.v0 = 1e-9;
  const model::LawParams p = law(x);
  const Run ex = run_limited(p, scene(x), "exact"), gs = run_limited(p, scene(x), "rk8pd");
  INFO("exact: " << (ex.ok ? "ok" : ex.error) << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
  REQUIRE(ex.ok);
  CHECK(ex.r.stuck);
  CHECK(ex.r.orbit);
  REQUIRE(gs.ok);
  CHECK(gs.r.stuck == ex.r.stuck);
  CHECK(std::fabs(gs.r.orbit_low - ex.r.orbit_low) <= 1e-8 * ex.r.max_overlap);
  CHECK(std::fabs(gs.r.orbit_high - ex.r.orbit_high) <= 1e-8 * ex.r.max_overlap);
}

// Regression (was a finding in integrate/): ~1e9 re-contacts (kp/k1 = 1.1: δ* = 2.2e-8 m ≪
// |f0|/k1 = 2e-6 m, the elastic core loses only W(δ*) per bounce). The exact solver refuses after
// max_events = 1e6 in ~0.5 s CPU with a clear message; rk8pd ran for minutes (> 120 s CPU) before
// its own limits. It now refuses after 17 re-contacts, naming its switch limit, because the loss
// per re-contact extrapolates beyond it (integrate/loop_events.cpp check_chattering).
TEST_CASE("chattering: a capture no engine can resolve is refused quickly", "[collide][chatter]") {
  Point x = base(1.1, 0.0);
  x.phi_f = 1e-6;
  x.f0 = true;
  x.v0 = 1e-9;
  const model::LawParams p = law(x);
  for (const char* m : {"exact", "rk8pd"}) {
    const Run r = run_limited(p, scene(x), m);
    INFO(m << ": " << (r.ok ? "ok" : r.error) << ", " << r.cpu_seconds << " s CPU");
    CHECK_FALSE(r.killed);
    CHECK_FALSE(r.ok);  // no engine resolves it: a refusal that names the limit
    CHECK((r.error.find("limit") != std::string::npos || r.error.find("max_events") != std::string::npos));
  }
}
