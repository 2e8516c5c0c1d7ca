// The fixed-step velocity-Verlet baseline converges to the exact solution at its expected order:
// 2 where the force is continuous (undamped, f0 = 0), 1 where the dashpot force jumps at
// contact (damped). The error at a given step oscillates with the phase of the step grid at
// each branch kink, so the order is measured on its envelope: the largest error over an octave
// of step counts N0 ≤ N < 2 N0 (dt = π √(m*/kp)/N).
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"
#include "model/law.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinRel;

namespace {
double envelope(const model::LawParams& p, const model::Scene& s, double exact, double n0) {
  double worst = 0.0;
  for (double n = n0; n < 2 * n0; n *= 1.02) {
    integrate::VerletOptions o;
    o.steps_per_period = n;
    worst = std::fmax(worst, std::fabs(integrate::collide_verlet(p, s, o).restitution - exact));
  }
  return worst;
}
// Least-squares slope of log2(envelope) against log2(N0) over N0 = 50 ... 400.
double observed_order(const model::LawParams& p, const model::Scene& s) {
  const double exact = analytic::collide(p, s).restitution;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (double n0 : {50.0, 100.0, 200.0, 400.0}) {
    const double x = std::log2(n0), y = std::log2(envelope(p, s, exact, n0));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  return -(n * sxy - sx * sy) / (n * sxx - sx * sx);
}
}  // namespace

TEST_CASE("Verlet: second order where the force is continuous", "[verlet]") {
  const double o1 = observed_order(table(0), scene(0.1));
  const double o2 = observed_order(table(100), scene(0.1));
  INFO("observed orders " << o1 << ", " << o2);  // measured: 2.03, 1.95
  CHECK(o1 > 1.8);
  CHECK(o1 < 2.3);
  CHECK(o2 > 1.8);
  CHECK(o2 < 2.3);
}

TEST_CASE("Verlet: first order where the dashpot force jumps at contact", "[verlet]") {
  model::LawParams p = table(30);
  p.gamma_n = 2;
  const double o = observed_order(p, scene(0.1));
  INFO("observed order " << o);  // measured: 1.01
  CHECK(o > 0.8);
  CHECK(o < 1.25);
}

TEST_CASE("Verlet at the DEM time step (pi/50) sqrt(m/kp): e_n error ~1e-4", "[verlet]") {
  for (const Case& c : standard_cases()) {
    if (c.p.gamma_n > 0 || c.p.viscous.on || c.p.f0 != 0) continue;
    INFO(c.name);
    const model::CollisionResult x = analytic::collide(c.p, c.s);
    const model::CollisionResult r = integrate::collide_verlet(c.p, c.s);
    REQUIRE(r.stuck == x.stuck);
    CHECK(std::fabs(r.restitution - x.restitution) < 5e-4);
    CHECK(rel(r.max_overlap, x.max_overlap) < 5e-4);
    CHECK(std::string(r.solver.method) == "verlet");
  }
}

TEST_CASE("Verlet with the per-step fixed_k2 reset: the sticking orbit converges", "[verlet]") {
  model::LawParams p = table(100);
  const model::CollisionResult x = analytic::collide(p, scene(0.25));  // consistent: dt → 0 limit
  p.conv.adhesive_reset = model::AdhesiveReset::fixed_k2;
  double prev = INFINITY;
  for (double n : {100.0, 400.0, 1600.0}) {
    integrate::VerletOptions o;
    o.steps_per_period = n;
    const model::CollisionResult r = integrate::collide_verlet(p, scene(0.25), o);
    REQUIRE(r.stuck);
    REQUIRE(r.orbit);
    const double err = std::fabs(r.orbit_high - x.orbit_high) + std::fabs(r.orbit_low - x.orbit_low);
    INFO("N " << n << " orbit error " << err);
    CHECK(err < 2e-4 * x.orbit_high * 100 / n);
    CHECK(err < prev);
    prev = err;
  }
}

TEST_CASE("Verlet reproduces the event sequence of the exact solution", "[verlet]") {
  for (double kc : {0.0, 100.0}) {
    const model::CollisionResult x = analytic::collide(table(kc), scene(0.1));
    integrate::VerletOptions o;
    o.steps_per_period = 400;
    const model::CollisionResult r = integrate::collide_verlet(table(kc), scene(0.1), o);
    REQUIRE(r.events.size() == x.events.size());
    for (std::size_t i = 0; i < x.events.size(); ++i) {
      CHECK(r.events[i].kind == x.events[i].kind);
      CHECK(r.events[i].branch == x.events[i].branch);
      CHECK(std::fabs(r.events[i].t - x.events[i].t) < 0.01 * x.events.back().t);
    }
    CHECK_THAT(r.contact_time, WithinRel(x.contact_time, 1e-4));  // interpolated crossings
  }
}

TEST_CASE("local Stokes number: GSL and Verlet agree as dt -> 0", "[verlet]") {
  // No exact solution with γ(|δ'|): the two engines share nothing but model::damping_at.
  model::LawParams p = table(30);
  p.viscous = {true, 2e-3, 0.5, 0.9};
  const double g = integrate::collide_gsl(p, scene(0.1)).restitution;
  double prev = INFINITY;
  for (double n : {200.0, 800.0, 3200.0}) {
    integrate::VerletOptions o;
    o.steps_per_period = n;
    const double d = std::fabs(integrate::collide_verlet(p, scene(0.1), o).restitution - g);
    INFO("N " << n << " |e_verlet - e_gsl| " << d);
    CHECK(d < 0.5 / n);  // first order (damped), coefficient measured ~0.05
    CHECK(d < prev);
    prev = d;
  }
}

TEST_CASE("the per-step fixed_k2 reset lags the consistent one by O(step) on the adhesive branch", "[verlet]") {
  // Walk down the adhesive branch in overlap steps Δ as a Verlet run does (one law evaluation,
  // one history commit per step): δmax lags model::consistent_reset by ~0.8 Δ — first order in
  // the history. The lag vanishes where the motion turns (Δ = |δ'| dt → 0), which is why the
  // outcomes above still converge at second order with fixed_k2.
  model::LawParams p = table(100);
  p.conv.adhesive_reset = model::AdhesiveReset::fixed_k2;
  double prev = NAN;
  for (double step : {1e-4, 5e-5, 2.5e-5}) {
    model::History h{0.02};
    double lag = 0.0;
    for (double d = 0.0112; d > 0.002; d -= step) {  // from just below δmin(0.02) = 0.01123
      h = model::hysteretic_force(p, h, d).next;
      lag = std::fmax(lag, std::fabs(h.delta_max - model::consistent_reset(p, d)));
    }
    INFO("step " << step << " lag " << lag);
    CHECK(lag > 0.5 * step);
    CHECK(lag < 1.0 * step);
    if (std::isfinite(prev)) CHECK_THAT(prev / lag, WithinRel(2.0, 0.05));
    prev = lag;
  }
}
