// Capture (analytic/capture.cpp): decided by model::trap_on_line at line entries and turning
// points, or by the settling limit of the closed form — orbit bounds and rest overlaps against
// closed forms (model.md §4, numerics.md "Sticking").
#include <catch2/catch.hpp>
#include <cmath>

#include "analytic/closed_forms.hpp"
#include "analytic/collide.hpp"
#include "section5.hpp"

using namespace luding;
using namespace luding::analytic;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using luding::testing::scene;
using luding::testing::table;

namespace {
const model::Event* find(const model::CollisionResult& r, model::EventKind k) {
  for (const model::Event& e : r.events)
    if (e.kind == k) return &e;
  return nullptr;
}
int count(const model::CollisionResult& r, model::EventKind k) {
  int n = 0;
  for (const model::Event& e : r.events) n += e.kind == k;
  return n;
}
}  // namespace

TEST_CASE("undamped orbit after a turn on the adhesive branch", "[capture]") {
  const model::LawParams p = table();
  const double v0 = 0.25, dmax = 0.025, ds = 0.03125;                               // v_s1 < v0 < v*: sticks
  const double k2 = p.k1 + (p.kp - p.k1) * dmax / ds, d0 = (1 - p.k1 / k2) * dmax;  // eq. (3), (4)
  const double dmin = k2 * d0 / (k2 + p.kc);                                        // eq. (5)
  // Speed at δmin from the line's energy, then the adhesive branch (½ δ'² − ½ kc δ² conserved)
  // turns at δt² = δmin² − u²/kc.
  const double u2 = k2 * (std::pow(dmax - d0, 2) - std::pow(dmin - d0, 2));
  const double dt = std::sqrt(dmin * dmin - u2 / p.kc);
  // eq. (6) A2 consistent: the new line through (δt, −kc δt); its orbit is [δt, 2 δ0' − δt].
  const double m2 = 0.5 * (dt + std::sqrt(dt * dt + 4 * (p.k1 + p.kc) * dt * ds / (p.kp - p.k1)));
  const double d02 = (1 - p.k1 / (p.k1 + (p.kp - p.k1) * m2 / ds)) * m2;
  REQUIRE(2 * d02 - dt <= m2);  // the orbit stays below the new line's top
  ExactReport rep;
  const model::CollisionResult r = collide(p, scene(v0), {}, rep);
  REQUIRE(r.stuck);
  CHECK(r.orbit);
  CHECK(r.restitution == 0.0);
  CHECK(std::isnan(r.contact_time));
  CHECK_THAT(r.orbit_low, WithinRel(dt, 1e-13));
  CHECK_THAT(r.orbit_high, WithinRel(2 * d02 - dt, 1e-13));
  // Decided at the turn itself (the entry to the reset line), not after any waiting.
  REQUIRE(find(r, model::EventKind::stuck) != nullptr);
  CHECK(find(r, model::EventKind::stuck)->t == r.events[r.events.size() - 2].t);
  CHECK(r.events[r.events.size() - 2].branch == model::Branch::unloading);
  // The orbit keeps ½ k2' (δt − δ0')² (its turning point energy, f0 = 0).
  const double k22 = p.k1 + (p.kp - p.k1) * m2 / ds;
  CHECK_THAT(rep.energy_left, WithinRel(0.5 * k22 * std::pow(dt - d02, 2), 1e-12));
}

TEST_CASE("undamped orbit on the first line (turn above delta_min)", "[capture]") {
  // kc > k1 and k2 (kc − k1) > 2 k1 kc (numerics.md, way 1): k2 = 400 at v0 = v* (300/400).
  const model::LawParams p = table(300);
  const double v0 = 0.3125 * 0.75, dmax = v0 / 10, k2 = 400, d0 = (1 - p.k1 / k2) * dmax;
  REQUIRE(2 * d0 - dmax > (k2 - p.k1) * dmax / (k2 + p.kc));  // lower turn above δmin
  const model::CollisionResult r = collide(p, scene(v0));
  REQUIRE(r.stuck);
  CHECK(r.orbit);
  CHECK_THAT(r.orbit_low, WithinRel(2 * d0 - dmax, 1e-13));
  CHECK_THAT(r.orbit_high, WithinRel(dmax, 1e-13));
  // Decided at the peak: the entry to the unloading line at (π/2)/ω1.
  CHECK_THAT(find(r, model::EventKind::stuck)->t, WithinRel(M_PI / 20, 1e-14));
  CHECK(count(r, model::EventKind::branch_change) == 0);
}

TEST_CASE("overdamped line: rest at delta0, decided by the closed form settling", "[capture]") {
  model::LawParams p = table(0);
  p.gamma_n = 50;  // η = γ/(2m*) = 25 > ω2: overdamped loading and line
  const double v0 = 0.3, eta = 25, s = std::sqrt(eta * eta - 100);
  // Overdamped loading δ = v0 e^{−ηt} sinh(st)/s peaks at tanh(s tp) = s/η, δmax = v0 e^{−η tp}/ω1.
  const double tp = std::atanh(s / eta) / s, dmax = v0 * std::exp(-eta * tp) / 10;
  const double k2 = p.k1 + (p.kp - p.k1) * dmax / 0.03125, d0 = (1 - p.k1 / k2) * dmax;
  ExactReport rep;
  const model::CollisionResult r = collide(p, scene(v0), {}, rep);
  REQUIRE(r.stuck);
  CHECK_FALSE(r.orbit);
  CHECK_THAT(r.max_overlap, WithinRel(dmax, 1e-13));
  CHECK_THAT(r.rest_overlap, WithinRel(d0, 1e-13));
  CHECK_THAT(rep.energy_left, WithinAbs(0.0, 1e-15));  // at rest at δ0: f_hys = 0, no f0
  CHECK_THAT(r.energy.plastic + r.energy.viscous, WithinRel(r.energy.impact, 1e-12));
}

TEST_CASE("damped capture by the pull-off force: rest at delta0 - f0/k2", "[capture]") {
  model::LawParams p = table();
  p.gamma_n = 3.0;
  p.f0 = -0.2;
  const model::CollisionResult r = collide(p, scene(0.05));
  REQUIRE(r.stuck);
  REQUIRE(count(r, model::EventKind::peak) == 1);
  REQUIRE(count(r, model::EventKind::branch_change) == 0);  // still on the peak's line
  // That line: δmax = max_overlap, k2 from eq. (3), δ0 from eq. (4) = residual_overlap.
  const double k2 = p.k1 + (p.kp - p.k1) * r.max_overlap / 0.03125;
  CHECK_THAT(r.residual_overlap, WithinRel((1 - p.k1 / k2) * r.max_overlap, 1e-13));
  CHECK_THAT(r.rest_overlap, WithinRel(r.residual_overlap - p.f0 / k2, 1e-13));
}

TEST_CASE("viscous sticking in the dent: the drift stops at delta + m* delta'/gamma", "[capture]") {
  model::LawParams p = table(0);
  p.gamma_n = 12.0;  // η = 6: underdamped (ω1 = 10)
  const double v0 = 0.3, eta = 6.0, w1d = 8.0;
  // Damped loading δ = (v0/ω1d) e^{−ηt} sin(ω1d t) peaks at tan(ω1d tp) = ω1d/η, where
  // δmax = v0 e^{−η tp}/ω1.
  const double dmax = v0 * std::exp(-eta * std::atan2(w1d, eta) / w1d) / 10;
  const double k2 = p.k1 + (p.kp - p.k1) * dmax / 0.03125, d0 = (1 - p.k1 / k2) * dmax;
  // From rest at δmax on the line, δ − δ0 = A e^{−ηt}(cos ωd t + η/ωd sin ωd t) reaches δ0 at
  // ωd t = π − atan(ωd/η) with δ' = −A (ω2²/ωd) e^{−ηt} sin(ωd t); the dent's drift (k = 0,
  // m* δ'' = −γ δ') then stops after m* |δ'|/γ.
  const double wd = std::sqrt(k2 - eta * eta), ta = (M_PI - std::atan2(wd, eta)) / wd;
  const double u = (dmax - d0) * k2 / wd * std::exp(-eta * ta) * std::sin(wd * ta);
  REQUIRE(d0 - u / 12.0 > 0.0);
  const model::CollisionResult r = collide(p, scene(v0));
  REQUIRE(r.stuck);
  CHECK_THAT(r.rest_overlap, WithinRel(d0 - u / 12.0, 1e-12));
  CHECK(r.events.back().branch == model::Branch::free);
}

TEST_CASE("pull-off force with the non-contact zone: e_far and the capture test", "[capture]") {
  model::LawParams p = table(20);
  p.f0 = -0.02;
  p.delta_c = 0.004;
  // §4: the only loss is the loop area W(δmax); e_far² = 1 − 2W/(m* v0²) while the loop closes
  // (the line's lower turn 2 δeq − δmax lies below δmin, δeq = δ0 − f0/k2).
  for (double v0 : {0.005, 0.011, 0.03, 0.1, 0.25}) {
    const double dm = closed::delta_max_f0(p, 1.0, v0), k2 = p.k1 + (p.kp - p.k1) * dm / 0.03125;
    const double d0 = (1 - p.k1 / k2) * dm, eq = d0 - p.f0 / k2, dmin = k2 * d0 / (k2 + p.kc);
    REQUIRE(2 * eq - dm < dmin);
    const model::CollisionResult r = collide(p, scene(v0));
    INFO("v0 = " << v0);
    REQUIRE_FALSE(r.stuck);
    CHECK_THAT(r.restitution * r.restitution, WithinRel(closed::e2_far(p, 1.0, v0), 1e-12));
    CHECK_THAT(r.max_overlap, WithinRel(dm, 1e-13));
  }
  // Capture iff W ≥ ½ m* v0²: the threshold from the closed form (bisection on W − ½ v0²).
  double lo = 0.003, hi = 0.006;  // W > ½ v0² at lo, < at hi
  REQUIRE(closed::captured_f0(p, 1.0, lo));
  REQUIRE_FALSE(closed::captured_f0(p, 1.0, hi));
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (closed::captured_f0(p, 1.0, mid) ? lo : hi) = mid;
  }
  CHECK(collide(p, scene(lo * (1 - 1e-9))).stuck);
  CHECK_FALSE(collide(p, scene(hi * (1 + 1e-9))).stuck);
}

TEST_CASE("reset none: orbit through the adhesive branch, or rest on the line", "[capture]") {
  model::LawParams p = table();
  p.conv.adhesive_reset = model::AdhesiveReset::none;
  const double v0 = 0.25, dmax = 0.025, k2 = p.k1 + (p.kp - p.k1) * dmax / 0.03125;
  const double d0 = (1 - p.k1 / k2) * dmax, dmin = k2 * d0 / (k2 + p.kc);  // eq. (3)–(5)
  // The adhesive branch turns at δt² = δmin² − u²/kc (as with the consistent reset), but the
  // line is kept: back through δmin, the motion climbs it to δmax again (energy), for ever.
  const double u2 = k2 * (std::pow(dmax - d0, 2) - std::pow(dmin - d0, 2));
  const model::CollisionResult r = collide(p, scene(v0));
  REQUIRE(r.stuck);
  CHECK(r.orbit);
  CHECK_THAT(r.orbit_low, WithinRel(std::sqrt(dmin * dmin - u2 / p.kc), 1e-13));
  CHECK_THAT(r.orbit_high, WithinRel(dmax, 1e-13));
  CHECK(r.events.back().branch == model::Branch::adhesive);
  // Damped: energy only decreases in the fixed potential, so the pair settles at the line's
  // equilibrium δ0 (f0 = 0), δmax from the damped loading: (v0/ω1) e^{−η tp}, tan(ωd tp) = ωd/η.
  p.gamma_n = 0.5;
  const double eta = 0.25, wd = std::sqrt(100 - eta * eta);
  const double dm = v0 / 10 * std::exp(-eta * std::atan2(wd, eta) / wd);
  const double k2d = p.k1 + (p.kp - p.k1) * dm / 0.03125;
  ExactReport rep;
  const model::CollisionResult d = collide(p, scene(v0), {}, rep);
  REQUIRE(d.stuck);
  CHECK_FALSE(d.orbit);
  CHECK_THAT(d.max_overlap, WithinRel(dm, 1e-13));
  CHECK_THAT(d.rest_overlap, WithinRel((1 - p.k1 / k2d) * dm, 1e-13));
  CHECK_THAT(rep.energy_left, WithinAbs(0.0, 1e-16));  // at δ0: no stored energy, no f0
}
