// The GSL event loop (default rk8pd, rel_tol 1e-10) against the closed forms of model.md §4 and
// against the exact piecewise solver (analytic/collide.hpp, closed form per branch): e_n,
// contact time, maxima, event times and branch sequence to ≤ 1e-9.
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic/closed_forms.hpp"
#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
double event_time(const model::CollisionResult& r, model::EventKind k) {
  for (const model::Event& e : r.events)
    if (e.kind == k) return e.t;
  return NAN;
}
}  // namespace

TEST_CASE("every standard regime agrees with the exact solver to 1e-9", "[exact]") {
  for (const Case& c : standard_cases()) {
    INFO(c.name);
    const model::CollisionResult r = integrate::collide_gsl(c.p, c.s);
    model::CollisionResult x = analytic::collide(c.p, c.s);
    if (c.p.conv.limit_force) {
      // Accounting differs on the clipped dent only: the exact solver takes f_hys = 0 there
      // (its branch force), this engine the law's k2 (δ − δ0) with the clip as dissipation.
      CHECK(std::fabs(r.energy.plastic + r.energy.viscous - x.energy.plastic - x.energy.viscous) <=
            1e-9 * x.energy.impact);
      x.energy.plastic = r.energy.plastic;
      x.energy.viscous = r.energy.viscous;
    }
    check_agrees(r, x, 1e-9);
  }
}

TEST_CASE("kc = 0 below v*: e = sqrt(k1/k2) and the closed-form contact time", "[exact]") {
  const model::LawParams p = table(0);
  for (double v0 : {0.01, 0.1, 0.3}) {
    INFO("v0 = " << v0);
    const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
    CHECK_THAT(r.restitution, WithinRel(analytic::closed::e_kc0(p, 1, v0), 1e-9));
    CHECK_THAT(r.contact_time, WithinRel(analytic::closed::contact_time_kc0(p, 1, v0), 1e-9));
    CHECK_THAT(r.max_overlap, WithinRel(v0 / 10.0, 1e-9));                            // δmax = v0/ω1
    CHECK_THAT(r.max_force, WithinRel(v0 * 10.0, 1e-9));                              // f_max = v0 √(m* k1)
    CHECK_THAT(event_time(r, model::EventKind::peak), WithinRel(M_PI / 20.0, 1e-9));  // (π/2)/ω1
  }
}

TEST_CASE("kc > 0 bouncing: e^2 of model.md §4 and the piecewise contact time", "[exact]") {
  const model::LawParams p = table(100);
  const double v0 = 0.1, w1 = 10.0;
  const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
  CHECK_THAT(r.restitution * r.restitution, WithinRel(analytic::closed::e2_below(p, 1, v0), 1e-9));
  // Loading quarter period; unloading δ − δ0 = A cos(ω2 t) from A = δmax − δ0 down to δmin;
  // adhesive δ'' = ωc² δ from (δmin, −v_min) to δ = 0: tanh(ωc t) = ωc δmin / v_min.
  const double dmax = v0 / w1, k2 = p.k1 + (p.kp - p.k1) * dmax / 0.03125, d0 = (1 - p.k1 / k2) * dmax;
  const double dmin = k2 * d0 / (k2 + p.kc), w2 = std::sqrt(k2), wc = std::sqrt(p.kc), a = dmax - d0;
  const double v_min = w2 * std::sqrt(a * a - (dmin - d0) * (dmin - d0));
  const double tc = M_PI / (2 * w1) + std::acos((dmin - d0) / a) / w2 + std::atanh(wc * dmin / v_min) / wc;
  CHECK_THAT(r.contact_time, WithinRel(tc, 1e-9));
  CHECK_THAT(r.residual_overlap, WithinRel(d0, 1e-9));
  REQUIRE(r.events.size() == 4);
  CHECK(r.events[2].branch == model::Branch::adhesive);
  CHECK_THAT(r.events[2].overlap, WithinRel(dmin, 1e-9));
}

TEST_CASE("above v*: both conventions, model.md §4 e^2", "[exact]") {
  for (auto conv : {model::AbovePlasticLimit::kp_line, model::AbovePlasticLimit::k1_unbounded}) {
    for (double kc : {0.0, 20.0}) {
      model::LawParams p = table(kc);
      p.conv.above_plastic_limit = conv;
      for (double v0 : {0.5, 3.0}) {
        INFO("kc " << kc << " v0 " << v0 << " k1_unbounded " << (conv != model::AbovePlasticLimit::kp_line));
        const double e2 = analytic::closed::e2_above(p, 1, v0);
        const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
        REQUIRE(r.stuck == (e2 <= 0));
        if (e2 > 0) CHECK_THAT(r.restitution * r.restitution, WithinRel(e2, 1e-9));
        check_agrees(r, analytic::collide(p, scene(v0)), 1e-9);
      }
    }
  }
}

TEST_CASE("damped elastic limit: e = exp(-eta pi / omega_1d), contact time pi/omega_1d", "[exact]") {
  model::LawParams p = table(0);
  p.kp = p.k1 * (1 + 1e-7);  // k2 − k1 = O(1e-14 k1): the elastic limit of model.md §4
  p.gamma_n = 4;
  const double eta = p.gamma_n / 2, w1d = std::sqrt(100 - eta * eta);
  const model::CollisionResult r = integrate::collide_gsl(p, scene(0.1));
  CHECK_THAT(r.restitution, WithinRel(std::exp(-eta * M_PI / w1d), 1e-9));
  CHECK_THAT(r.contact_time, WithinRel(M_PI / w1d, 1e-9));
  CHECK_THAT(r.restitution, WithinRel(analytic::closed::e_damped_elastic(p, 1), 1e-9));
}

TEST_CASE("f0 with a non-contact range: e_far^2 = 1 - 2 W/(m v0^2), capture iff W >= m v0^2/2", "[exact]") {
  model::LawParams p = table(50);
  p.f0 = -0.5;
  p.delta_c = 0.005;
  for (double v0 : {0.15, 0.2, 0.25}) {  // δmax ≤ δ* (the closed form's range)
    INFO("v0 " << v0);
    const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
    const bool captured = analytic::closed::captured_f0(p, 1, v0);
    CHECK(r.stuck == captured);
    if (!captured) CHECK_THAT(r.restitution * r.restitution, WithinRel(analytic::closed::e2_far(p, 1, v0), 1e-9));
    CHECK_THAT(r.max_overlap, WithinRel(analytic::closed::delta_max_f0(p, 1, v0), 1e-9));
    CHECK(r.events.front().kind == model::EventKind::enter_range);
  }
}

TEST_CASE("limitForce, elastic limit: the force is lost where k x + gamma x' = 0", "[exact]") {
  model::LawParams p = table(0);
  p.kp = p.k1 * (1 + 1e-7);
  p.gamma_n = 3;
  p.conv.limit_force = true;
  // x = (v0/ωd) e^{−ηt} sin ωd t; F ∝ (ω1² − 2η²)/ωd sin + 2η cos = 0 at t_f in (π/2, π)/ωd,
  // then free flight at x'(t_f) through the remaining overlap x(t_f).
  const double v0 = 0.1, eta = 1.5, w1 = 10, wd = std::sqrt(w1 * w1 - eta * eta);
  const double tf = (M_PI - std::atan(2 * eta * wd / (w1 * w1 - 2 * eta * eta))) / wd;
  const double x = v0 / wd * std::exp(-eta * tf) * std::sin(wd * tf);
  const double xd = v0 * std::exp(-eta * tf) * (std::cos(wd * tf) - eta / wd * std::sin(wd * tf));
  const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
  CHECK_THAT(r.restitution, WithinRel(-xd / v0, 1e-9));
  CHECK_THAT(r.contact_time, WithinRel(tf + x / -xd, 1e-9));
  CHECK(r.max_force >= 0.0);
}

TEST_CASE("record_trajectory: ordered samples on the exact solution", "[exact]") {
  integrate::GslOptions o;
  o.record_trajectory = true;
  const model::LawParams p = table(100);
  const model::CollisionResult r = integrate::collide_gsl(p, scene(0.1), o);
  REQUIRE(r.trajectory.size() > 50);  // step ends, events and the interpolant in between
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) CHECK(r.trajectory[i].t >= r.trajectory[i - 1].t);
  // Loading from δ = 0 at v0: δ(t) = (v0/ω1) sin ω1 t until the peak at (π/2)/ω1; between
  // step ends the samples come from the quintic Hermite interpolant (error ~h⁶).
  double worst = 0.0;
  for (const model::Sample& s : r.trajectory) {
    if (s.branch != model::Branch::loading) continue;
    worst = std::fmax(worst, std::fabs(s.overlap - 0.01 * std::sin(10 * s.t)) / 0.01);
    CHECK(std::fabs(s.force - p.k1 * s.overlap) < 1e-12);
  }
  INFO("worst relative deviation " << worst);
  CHECK(worst < 1e-6);
  CHECK(r.trajectory.back().t == r.events.back().t);
  CHECK(integrate::collide_gsl(p, scene(0.1)).trajectory.empty());
}
