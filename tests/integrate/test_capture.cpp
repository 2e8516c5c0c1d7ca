// Capture decided from the dynamics, never by a time-out: the undamped orbit after a turn on
// the adhesive branch, the sticking onset v_s1 of model.md §4, rest after an overdamped creep,
// and the damped drift that stops inside the force-free dent.
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic/closed_forms.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"
#include "model/law.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinRel;

TEST_CASE("undamped sticking: the orbit on the reset line after the adhesive turn", "[capture]") {
  const model::LawParams p = table(100);
  const double v0 = 0.25;
  // Closed form (m* = 1): load to δmax = v0/ω1; unload on the k2 line to δmin with
  // ½ v² = ½ k2 [(δmax − δ0)² − (δmin − δ0)²]; on f = −kc δ, ½ v² − ½ kc δ² is conserved, so the
  // motion turns at δt² = δmin² − v²/kc; the consistent reset puts the new line through (δt, −kc δt)
  // and the undamped orbit on it is [δt, 2 δ0' − δt] (eq = δ0' since f0 = 0).
  const double dmax = v0 / 10;
  const model::Line l = model::unloading_line(p, dmax);
  const double dmin = model::delta_min(p, l);
  const double v2 = l.k2 * ((dmax - l.delta0) * (dmax - l.delta0) - (dmin - l.delta0) * (dmin - l.delta0));
  const double dt = std::sqrt(dmin * dmin - v2 / p.kc);
  const model::Line l2 = model::unloading_line(p, model::consistent_reset(p, dt));
  REQUIRE(l.k2 / p.k1 >= 2 + p.k1 / p.kc);  // model.md §4 sticking criterion
  const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
  REQUIRE(r.stuck);
  CHECK(r.orbit);
  CHECK(std::isnan(r.contact_time));
  CHECK(r.restitution == 0.0);
  CHECK_THAT(r.orbit_low, WithinRel(dt, 1e-9));
  CHECK_THAT(r.orbit_high, WithinRel(2 * l2.delta0 - dt, 1e-9));
  CHECK(r.events.back().kind == model::EventKind::stuck);
}

TEST_CASE("sticking onset by bisection on the stuck flag is v_s1 of model.md §4", "[capture]") {
  const model::LawParams p = table(100);
  double lo = 0.1, hi = 0.2;  // rebounds at 0.1, sticks at 0.2 (v_s1 = 0.15625)
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (integrate::collide_gsl(p, scene(mid)).stuck ? hi : lo) = mid;
  }
  CHECK_THAT(0.5 * (lo + hi), WithinRel(analytic::closed::v_s1(p, 1), 1e-8));
}

TEST_CASE("overdamped creep: rest at the dent of the line after the peak", "[capture]") {
  model::LawParams p = table(30);
  p.gamma_n = 60;  // η = 30 > ω of every line (≤ √500): no oscillation anywhere
  const double v0 = 0.3, eta = 30, beta = std::sqrt(eta * eta - 100);
  // Overdamped loading x = (v0/β) e^{−ηt} sinh βt peaks at tanh βt = β/η; from there the
  // overdamped k2 line creeps to δ0 = (1 − k1/k2) δmax without another turning point.
  const double tp = std::atanh(beta / eta) / beta;
  const double dmax = v0 / beta * std::exp(-eta * tp) * std::sinh(beta * tp);
  const model::Line l = model::unloading_line(p, dmax);
  const model::CollisionResult r = integrate::collide_gsl(p, scene(v0));
  REQUIRE(r.stuck);
  CHECK_FALSE(r.orbit);
  CHECK_THAT(r.max_overlap, WithinRel(dmax, 1e-9));
  CHECK_THAT(r.rest_overlap, WithinRel(l.delta0, 1e-9));
  CHECK_THAT(r.events.back().t, WithinRel(tp, 1e-9));  // decided at the peak, not after a wait
}

TEST_CASE("damped dent: stops inside when m* v/gamma is shorter than the overlap left", "[capture]") {
  model::LawParams p = table(0);
  p.gamma_n = 12;
  const model::CollisionResult r = integrate::collide_gsl(p, scene(0.1));
  REQUIRE(r.stuck);
  // The decision is taken on entering the dent (event branch `free`, overlap δ0): the rest
  // overlap lies inside it.
  const model::Event& entry = r.events[r.events.size() - 2];
  CHECK(entry.branch == model::Branch::free);
  CHECK(r.rest_overlap > 0.0);
  CHECK(r.rest_overlap < entry.overlap);
  CHECK(r.events.back().t == entry.t);
  // Weaker damping: the same dent is crossed (model.md: the dent still dissipates).
  p.gamma_n = 8;
  CHECK_FALSE(integrate::collide_gsl(p, scene(0.1)).stuck);
}
