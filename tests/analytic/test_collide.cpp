// The exact solver (analytic/collide.hpp) against the closed forms of model.md §4, regime by
// regime; event times against the closed-form motion of each branch; scale invariance.
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <stdexcept>

#include "analytic/closed_forms.hpp"
#include "analytic/collide.hpp"
#include "model/damping.hpp"
#include "section5.hpp"

using namespace luding;
using namespace luding::analytic;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using luding::testing::scene;
using luding::testing::table;

namespace {
model::CollisionResult run(const model::LawParams& p, double v0, double m = 1.0) { return collide(p, scene(v0, m)); }
double event_time(const model::CollisionResult& r, model::EventKind k, int nth = 0) {
  for (const model::Event& e : r.events)
    if (e.kind == k && nth-- == 0) return e.t;
  return NAN;
}
// Sticking window bound: bisection on the stuck flag between a rebounding and a sticking v0.
double stick_bound(const model::LawParams& p, double rebound, double stick) {
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (rebound + stick);
    (run(p, mid).stuck ? stick : rebound) = mid;
  }
  return 0.5 * (rebound + stick);
}
}  // namespace

TEST_CASE("kc = 0 below v*: e = sqrt(k1/k2), contact time, peak", "[collide]") {
  const model::LawParams p = table(0);
  for (double v0 : {0.001, 0.1, 0.3}) {
    const model::CollisionResult r = run(p, v0);
    INFO("v0 = " << v0);
    CHECK_FALSE(r.stuck);
    CHECK_THAT(r.restitution, WithinRel(closed::e_kc0(p, 1.0, v0), 1e-13));
    CHECK_THAT(r.contact_time, WithinRel(closed::contact_time_kc0(p, 1.0, v0), 1e-13));
    CHECK_THAT(r.max_overlap, WithinRel(closed::delta_max(p, 1.0, v0), 1e-14));  // v0/ω1
    CHECK_THAT(r.max_force, WithinRel(v0 * std::sqrt(p.k1), 1e-14));             // v0 √(m* k1)
    const double k2 = closed::k2_after(p, 1.0, v0);
    CHECK_THAT(r.residual_overlap, WithinRel((1 - p.k1 / k2) * v0 / 10, 1e-14));  // eq. (4)
    CHECK_THAT(event_time(r, model::EventKind::peak), WithinRel(closed::time_to_peak(p, 1.0), 1e-14));
    CHECK_THAT(r.exit_velocity, WithinRel(r.restitution * v0, 1e-15));
  }
}

TEST_CASE("above v*: both conventions, with and without adhesion", "[collide]") {
  for (double kc : {0.0, 100.0}) {
    for (auto conv : {model::AbovePlasticLimit::kp_line, model::AbovePlasticLimit::k1_unbounded}) {
      model::LawParams p = table(kc);
      p.conv.above_plastic_limit = conv;
      for (double v0 : {0.4, 2.0, 20.0}) {
        const double e2 = closed::e2_above(p, 1.0, v0);
        const model::CollisionResult r = run(p, v0);
        INFO("kc = " << kc << " k1_unbounded = " << (conv != model::AbovePlasticLimit::kp_line) << " v0 = " << v0);
        REQUIRE(r.stuck == (e2 <= 0));
        if (e2 > 0) CHECK_THAT(r.restitution * r.restitution, WithinRel(e2, 1e-12));
        // kp_line: the dent is δ0* = φf a12; k1_unbounded: δ0 = (1 − k1/kp) v0/ω1 (eq. 4).
        const double d0 = conv == model::AbovePlasticLimit::kp_line ? 0.025 : 0.8 * v0 / 10;
        CHECK_THAT(r.residual_overlap, WithinRel(d0, 1e-13));
      }
    }
  }
}

TEST_CASE("kc > 0 below v*: e^2 of the adhesive loop", "[collide]") {
  const model::LawParams p = table();
  for (double v0 : {1e-4, 0.05, 0.1, 0.15}) {
    const model::CollisionResult r = run(p, v0);
    INFO("v0 = " << v0);
    REQUIRE_FALSE(r.stuck);
    CHECK_THAT(r.restitution * r.restitution, WithinRel(closed::e2_below(p, 1.0, v0), 1e-12));
  }
}

TEST_CASE("sticking window: v_s1 and v_r2 closed forms", "[collide]") {
  model::LawParams p = table();
  const double vs1 = closed::v_s1(p, 1.0), vr2 = closed::v_r2(p, 1.0);
  CHECK(run(p, 0.999 * vs1).restitution > 0);
  CHECK(run(p, 1.001 * vs1).stuck);
  CHECK_THAT(stick_bound(p, 0.5 * vs1, 1.5 * vs1), WithinRel(vs1, 1e-9));
  CHECK_THAT(stick_bound(p, 1.1 * vr2, 0.95 * vr2), WithinRel(vr2, 1e-9));
  // k1_unbounded: e² = k1/kp − kc (kp − k1)²/(k1 kp (kp + kc)) < 0 here: no top to the window.
  p.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;
  for (double v0 : {0.5, 5.0, 500.0}) CHECK(run(p, v0).stuck);
}

TEST_CASE("event times against the closed-form branches", "[collide]") {
  const model::LawParams p = table();
  const double v0 = 0.1, dmax = 0.01, k2 = closed::k2_after(p, 1.0, v0);
  const double d0 = (1 - p.k1 / k2) * dmax, dmin = k2 * d0 / (k2 + p.kc);  // eq. (4), (5)
  const model::CollisionResult r = run(p, v0);
  // Loading δ = (v0/ω1) sin(ω1 t): peak at (π/2)/ω1.
  const double tp = M_PI / 20;
  CHECK_THAT(event_time(r, model::EventKind::peak), WithinRel(tp, 1e-14));
  // Unloading δ = δ0 + (δmax − δ0) cos(ω2 t) reaches δmin at acos(...)/ω2.
  const double w2 = std::sqrt(k2), ta = std::acos((dmin - d0) / (dmax - d0)) / w2;
  CHECK_THAT(event_time(r, model::EventKind::branch_change), WithinRel(tp + ta, 1e-14));
  // Adhesive branch δ = δmin cosh(ωc t) − (u/ωc) sinh(ωc t), u = speed at δmin: δ = 0 at
  // tanh(ωc t) = ωc δmin / u.
  const double u = w2 * std::sqrt(std::pow(dmax - d0, 2) - std::pow(dmin - d0, 2));
  const double wc = std::sqrt(p.kc), ts = std::atanh(wc * dmin / u) / wc;
  CHECK_THAT(event_time(r, model::EventKind::separation), WithinRel(tp + ta + ts, 1e-14));
  CHECK_THAT(r.contact_time, WithinRel(tp + ta + ts, 1e-14));
  // u at δ = 0: energy on the adhesive branch, ½ u_out² = ½ u² − ½ kc δmin².
  CHECK_THAT(r.exit_velocity, WithinRel(std::sqrt(u * u - p.kc * dmin * dmin), 1e-13));
}

TEST_CASE("damped elastic limit reproduces eq. (10)", "[collide]") {
  model::LawParams p = table(0);
  p.kp = p.k1 * (1 + 1e-9);  // k2 − k1 ~ 1e-15 k1 at these overlaps: elastic to 1e-15
  for (double e : {0.1, 0.5, 0.9}) {
    p.gamma_n = model::gamma_from_restitution(e, 2.0, p.k1);
    const model::CollisionResult r = run(p, 0.2, 2.0);
    INFO("e = " << e);
    CHECK_THAT(r.restitution, WithinRel(e, 1e-12));
    CHECK_THAT(r.restitution, WithinRel(closed::e_damped_elastic(p, 2.0), 1e-12));
    // Contact time π/ω1d: δ = (v0/ωd) e^{−ηt} sin(ωd t) returns to 0 after half a period.
    const double eta = p.gamma_n / 4.0, wd = std::sqrt(50.0 - eta * eta);
    CHECK_THAT(r.contact_time, WithinRel(M_PI / wd, 1e-12));
  }
}

TEST_CASE("viscous on, stokes = impact: e(St) in the elastic limit (eq. 11)", "[collide]") {
  model::LawParams p = table(0);
  p.kp = p.k1 * (1 + 1e-9);
  p.viscous = {true, 1e-3, 0.5, 0.9};
  p.conv.stokes = model::StokesMode::impact;
  const model::Scene s = scene(0.3);
  REQUIRE(supports(p, s));
  const double st = model::stokes_number(p.viscous, s.pair, 0.3);
  const double e = model::legendre_restitution(p.viscous, st);
  CHECK_THAT(collide(p, s).restitution, WithinRel(e, 1e-12));
}

TEST_CASE("the same dimensionless collision in any SI magnitudes", "[collide]") {
  model::LawParams p = table();
  p.gamma_n = 3.0;
  p.f0 = -0.2;
  p.delta_c = 0.004;
  const double v0 = 1.0;
  const model::CollisionResult ref = run(p, v0);
  REQUIRE_FALSE(ref.stuck);
  // Stiffnesses × 1e6, mass × 1e-6: T × 1e-6; v0 × 1e6 keeps D, f0 × 1e6 keeps f0/(k1 D).
  model::LawParams q = p;
  q.k1 *= 1e6;
  q.kp *= 1e6;
  q.kc *= 1e6;
  q.f0 *= 1e6;
  const model::CollisionResult a = run(q, v0 * 1e6, 1e-6);
  CHECK_THAT(a.restitution, WithinRel(ref.restitution, 1e-13));
  CHECK_THAT(a.contact_time, WithinRel(ref.contact_time * 1e-6, 1e-13));
  // Lengths × 1e-3 (a12, δc), v0 × 1e-3, f0 × 1e-3.
  q = p;
  q.a12 *= 1e-3;
  q.delta_c *= 1e-3;
  q.f0 *= 1e-3;
  const model::CollisionResult b = run(q, v0 * 1e-3);
  CHECK_THAT(b.restitution, WithinRel(ref.restitution, 1e-13));
  CHECK_THAT(b.max_overlap, WithinRel(ref.max_overlap * 1e-3, 1e-13));
}

TEST_CASE("adhesive resets: fixed_k2 is consistent (dt -> 0), none keeps e^2", "[collide]") {
  model::LawParams p = table();
  const model::CollisionResult c = run(p, 0.25);
  p.conv.adhesive_reset = model::AdhesiveReset::fixed_k2;
  const model::CollisionResult f = run(p, 0.25);
  CHECK(f.stuck == c.stuck);
  CHECK(f.orbit_low == c.orbit_low);
  // The reset only matters on reloading: the single loop below v_s1 is unchanged.
  p.conv.adhesive_reset = model::AdhesiveReset::none;
  CHECK_THAT(std::pow(run(p, 0.1).restitution, 2), WithinRel(closed::e2_below(p, 1.0, 0.1), 1e-12));
}

TEST_CASE("unsupported scenes throw, supports() says so", "[collide]") {
  model::LawParams p = table();
  model::Scene s = scene(0.1);
  CHECK(supports(p, s));
  s.angle_deg = 30;
  CHECK_FALSE(supports(p, s));
  CHECK_THROWS_AS(collide(p, s), std::invalid_argument);
  s.angle_deg = 0;
  p.viscous = {true, 1e-3, 0.5, 0.9};  // stokes = local by default
  CHECK_FALSE(supports(p, s));
  CHECK_THROWS_AS(collide(p, s), std::invalid_argument);
  p.viscous.on = false;
  s.approach_speed = 0;
  CHECK_THROWS_AS(collide(p, s), std::invalid_argument);
}

TEST_CASE("max_events is a real limit", "[collide]") {
  ExactOptions o;
  o.max_events = 2;
  CHECK_THROWS_AS(collide(table(), scene(0.1), o), std::runtime_error);
}

TEST_CASE("near the sticking onset: slow crossings keep their accuracy", "[collide]") {
  // v0 → v_s1: the adhesive branch is left with u_out → 0 (e² → 0), the undamped closed-form
  // crossings of solver.cpp take the speed from the angle, not from v² = v0² − .... Contact time
  // against the closed-form branches of "event times" in long double; its condition number is
  // that of atanh(ωc δmin/u), u²/u_out², so the tolerance is 10 ε of that.
  const model::LawParams p = table();
  const long double vs1 = closed::v_s1(p, 1.0);
  for (int k = 2; k <= 6; ++k) {
    const double v0 = double(vs1 * (1 - std::pow(10.0L, -k)));
    const model::CollisionResult r = run(p, v0);
    REQUIRE_FALSE(r.stuck);
    const long double k1 = p.k1, kc = p.kc, vstar = closed::v_star(p, 1.0);
    const long double k2 = k1 + (p.kp - k1) * v0 / vstar, dmax = v0 / 10.0L;  // ω1 = 10
    const long double d0 = (1 - k1 / k2) * dmax, dmin = k2 * d0 / (k2 + kc);
    const long double u2 = k2 * ((dmax - d0) * (dmax - d0) - (dmin - d0) * (dmin - d0));
    const long double tc = M_PI / 20 + std::acos((dmin - d0) / (dmax - d0)) / std::sqrt(k2) +
                           std::atanh(std::sqrt(kc) * dmin / std::sqrt(u2)) / std::sqrt(kc);
    const double cond = double(u2 / (u2 - kc * dmin * dmin));
    INFO("v0 = v_s1 (1 - 1e-" << k << "), condition " << cond);
    CHECK_THAT(r.contact_time, WithinRel(double(tc), 10 * DBL_EPSILON * cond));
    CHECK_THAT(r.restitution * r.restitution, WithinAbs(closed::e2_below(p, 1.0, v0), 4 * DBL_EPSILON));
  }
}
