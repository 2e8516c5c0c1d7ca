// Undamped level crossings in closed form (analytic/crossing.cpp): a slow entry into the
// non-contact range is an excursion ψ = r t ≫ 1 on the ramp (w2 < 0), where the tanh half-angle
// form amplifies rounding by e^ψ/4; the contact speed, time and first peak against the closed
// forms of the ramp, and the energy balance of long chattering captures that start that way.
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>

#include "analytic/collide.hpp"
#include "analytic/crossing.hpp"
#include "model/damping.hpp"
#include "model/law.hpp"

using namespace luding;
using namespace luding::analytic;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Powers of two (k1 = 64 N/m, m* = 1 kg, T = 1/8 s, δc = 2^-7 m, f0 = −k1 δc/4, so that
// k = f0/δc = −16 N/m, r = 4/s): the scaled ramp force at the entry, β − w2 x0 with
// β = −f0/(k1 v0 T) and x0 = −δc/(v0 T), is then exactly 0 for any v0 (both are 2^-6/v0 rounded
// once). Otherwise its rounding, ε |f0|, is a force offset on which the entry time depends as
// sinh ψ (an ill-conditioned input, not an error of the crossing).
model::LawParams ramp_law(double kc, double kp, double phi_f, double gamma) {
  model::LawParams p;
  p.k1 = 64;
  p.kp = kp;
  p.kc = kc;
  p.phi_f = phi_f;
  p.a12 = 0.5;
  p.delta_c = 1.0 / 128;
  p.f0 = -0.25 * p.k1 * p.delta_c;
  p.gamma_n = gamma;
  return p;
}
model::Scene scene(double v0, double m) {
  model::Scene s;
  s.pair = {m, 0.25};
  s.approach_speed = v0;
  return s;
}
// The energy the collision moves (impact + the work of f0 on the way in, as tests/stress):
// the scale of the balance when the impact energy itself is negligible against the well.
double dynamic(const model::LawParams& p, const model::CollisionResult& r) {
  return r.energy.impact + std::fabs(p.f0) * (0.5 * p.delta_c + r.max_overlap);
}
double imbalance(const model::CollisionResult& r) {
  const model::Energy& e = r.energy;
  return e.impact - e.rebound - e.plastic - e.viscous - e.friction - e.left;
}
const model::Event* first(const model::CollisionResult& r, model::EventKind k) {
  for (const model::Event& e : r.events)
    if (e.kind == k) return &e;
  return nullptr;
}
}  // namespace

TEST_CASE("slow entry through the non-contact range: contact speed, time and peak", "[crossing]") {
  // On the ramp F = f0 (1 + δ/δc) (eq. 8), so u = δ + δc obeys u'' = r² u, r² = |f0|/(m* δc):
  // from u = 0, u' = v0 it is u = v0 sinh(rt)/r, contact at ψ = asinh(r δc/v0) with the speed
  // √(v0² + |f0| δc/m*). Undamped the loading line then peaks at k1 δ² − 2|f0| δ = m* vc².
  const model::LawParams p = ramp_law(64, 320, 0.05, 0.0);  // model.md §5 ratios kc/k1, kp/k1
  const double m = 1.0, r = std::sqrt(std::fabs(p.f0) / (m * p.delta_c));
  for (double v0 : {1e-3, 1e-6, 1e-9}) {  // ψ ≈ 4.1, 11.0, 17.9
    ExactOptions o;
    o.record_trajectory = true;
    o.samples_per_piece = 1;  // the sample of a piece is its start: the state after the event
    const model::CollisionResult res = collide(p, scene(v0, m), o);
    const double psi = std::asinh(r * p.delta_c / v0);
    const double vc = std::sqrt(v0 * v0 + std::fabs(p.f0) * p.delta_c / m);
    INFO("v0 = " << v0 << ", psi = " << psi);
    const model::Event* c = first(res, model::EventKind::contact_start);
    REQUIRE(c != nullptr);
    CHECK_THAT(c->t, WithinRel(psi / r, 8 * DBL_EPSILON));
    const model::Sample* at = nullptr;
    for (const model::Sample& s : res.trajectory)
      if (s.branch == model::Branch::loading && at == nullptr) at = &s;
    REQUIRE(at != nullptr);
    // Any engine that evaluates the motion at the crossing time errs by ~ε ψ in cosh ψ (the
    // root finder before the closed form: 11 ε at ψ = 11); the tanh form erred by 5e-9 at ψ = 18.
    CHECK_THAT(at->rate, WithinRel(vc, 2 * DBL_EPSILON * (1 + psi)));
    const double dmax = (std::fabs(p.f0) + std::sqrt(p.f0 * p.f0 + p.k1 * m * vc * vc)) / p.k1;
    REQUIRE(dmax < model::delta_star(p));  // the loading line, no plastic limit
    CHECK_THAT(res.max_overlap, WithinRel(dmax, 8 * DBL_EPSILON));
  }
}

TEST_CASE("long chattering captures after a slow entry keep the energy balance", "[crossing]") {
  // Each re-contact in the f0 well is a short excursion; the slow entry is the one with ψ ≫ 1.
  // Rounding of ε per event over ~1e4 events stays ≤ 1e-12 of the energy moved; the entry's
  // speed from the tanh form (one crossing) cost 1e-9 to 1e-8 of it.
  SECTION("powers of two: kp/k1 1e6, kc/k1 1e3, phi_f 1e-6, v0 1e-9") {
    const model::LawParams p = ramp_law(1e3 * 64, 1e6 * 64, 1e-6, 4.0);
    const model::CollisionResult r = collide(p, scene(1e-9, 1.0));
    REQUIRE(r.stuck);
    CHECK(r.events.size() > 10000);
    CHECK(std::fabs(imbalance(r)) <= 1e-12 * dynamic(p, r));  // the tanh form: 3.0e-9
  }
  SECTION("stress grid point: kp/k1 1e6, kc/k1 1e3, phi_f 1e-6, v0 1e-9, e 0.06, pair") {
    // tests/stress/stress.hpp: glass beads R = 1 and 2 mm, ρ = 2000 kg/m³, k1 = 1000 N/m,
    // δc = 0.01 (Ri + Rj), f0 = −0.2 k1 δc, γ from e = 0.06 (eq. 10).
    const double mi = 2000.0 * 4.0 / 3.0 * M_PI * 1e-9, mj = 8 * mi, m = mi * mj / (mi + mj);
    model::LawParams p;
    p.k1 = 1000;
    p.kp = 1e6 * p.k1;
    p.kc = 1e3 * p.k1;
    p.phi_f = 1e-6;
    p.a12 = 2 * (2e-3 / 3);
    p.delta_c = 0.01 * 3e-3;
    p.f0 = -0.2 * p.k1 * p.delta_c;
    p.gamma_n = model::gamma_from_restitution(0.06, m, p.k1);
    model::Scene s = scene(1e-9, m);
    s.pair.r_eff = 2e-3 / 3;
    const model::CollisionResult r = collide(p, s);
    REQUIRE(r.stuck);
    CHECK(r.events.size() > 1000);
    CHECK(std::fabs(imbalance(r)) <= 1e-12 * dynamic(p, r));  // regression: 1.1e-8
  }
}

// level_crossing (analytic/crossing.hpp) returns its crossing as a value: the time, and the
// state there when the search has it. On x'' + x = 0 from (0, 1), x = sin t: the level 1/2 is
// crossed upward at t = π/6 with x' = cos(π/6) = √3/2 (closed form, undamped branch).
TEST_CASE("level crossing as a value: the undamped closed form", "[crossing]") {
  const Motion mo({1.0, 0.0, 0.0}, 0.0, 1.0);
  const Zero turn = mo.next_turning();
  const Phase end = mo.at(turn);
  long evals = 0;
  const detail::Crossing c = detail::level_crossing(mo, mo.direction(), 0.5, +1, turn.t, end, evals);
  CHECK_THAT(c.t, WithinRel(M_PI / 6, 1e-15));
  REQUIRE(c.known);
  CHECK(c.at.x == 0.5);
  CHECK_THAT(c.at.v, WithinRel(std::sqrt(3.0) / 2, 1e-15));
  CHECK(evals == 0);  // closed form: no evaluation of the motion
  // Downward guards, levels beyond the turning point (x ≤ 1) and levels already passed: none.
  CHECK(std::isinf(detail::level_crossing(mo, mo.direction(), 0.5, -1, turn.t, end, evals).t));
  CHECK(std::isinf(detail::level_crossing(mo, mo.direction(), 1.5, +1, turn.t, end, evals).t));
  CHECK(std::isinf(detail::level_crossing(mo, mo.direction(), -0.5, +1, turn.t, end, evals).t));
  // A level the piece starts on counts at once, moving through it in its direction.
  const detail::Crossing on = detail::level_crossing(mo, mo.direction(), 0.0, +1, turn.t, end, evals);
  CHECK(on.t == 0.0);
  CHECK(!on.known);
}

// Damped (η = 0.3): no closed form for the time, so the root finder decides; its state at the
// root (when returned) is the motion's own there, and the crossing is on the level to round-off.
TEST_CASE("level crossing as a value: the damped root and its state", "[crossing]") {
  const Motion mo({1.0, 0.3, 0.0}, 0.0, 1.0);
  const Zero turn = mo.next_turning();
  const Phase end = mo.at(turn);
  long evals = 0;
  const detail::Crossing c = detail::level_crossing(mo, mo.direction(), 0.4, +1, turn.t, end, evals);
  REQUIRE(c.t > 0.0);
  REQUIRE(c.t < turn.t);
  CHECK(evals > 0);
  const Phase exact = mo.at(c.t);
  CHECK_THAT(exact.x, WithinAbs(0.4, 1e-15));
  if (c.known) {
    CHECK_THAT(c.at.x, WithinAbs(exact.x, 1e-15));
    CHECK_THAT(c.at.v, WithinAbs(exact.v, 1e-15));
  }
}
