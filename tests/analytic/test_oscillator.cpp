// The linear oscillator of every branch (analytic/oscillator.hpp) against an independent
// reference: the Taylor series of the ODE x'' + 2η x' + w2 x = β itself, summed in long double
// (d0 = x0, d1 = v0, d2 = β − 2η v0 − w2 x0, d_n = −2η d_{n−1} − w2 d_{n−2}), in every regime.
#include <catch2/catch.hpp>
#include <cmath>

#include "analytic/oscillator.hpp"

using namespace luding::analytic;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
struct Ref {
  long double x, v;
};
// Entire function: the series converges for every t; 400 terms in long double for |rate t| ≲ 10.
Ref series(const Oscillator& o, double x0, double v0, double t) {
  long double d[402];
  d[0] = x0;
  d[1] = v0;
  d[2] = o.beta - 2.0L * o.eta * v0 - (long double)o.w2 * x0;
  for (int n = 3; n < 402; ++n) d[n] = -2.0L * o.eta * d[n - 1] - (long double)o.w2 * d[n - 2];
  long double x = 0, v = 0, p = 1;  // p = t^n / n!
  for (int n = 0; n < 401; ++n) {
    x += d[n] * p;
    v += d[n + 1] * p;
    p *= (long double)t / (n + 1);
  }
  return {x, v};
}
struct Case {
  const char* regime;
  Oscillator o;
  double x0, v0;
};
const Case kCases[] = {
    {"undamped loading", {1.0, 0.0, 0.0}, 0.0, 1.0},
    {"underdamped k2 line", {3.56, 0.3, 3.56 * 0.4}, 1.0, 0.0},
    {"near critical below", {0.25 * (1 + 1e-13), 0.5, 0.1}, 0.0, 1.0},
    {"critical", {0.25, 0.5, 0.1}, 0.0, 1.0},
    {"near critical above", {0.25 * (1 - 1e-13), 0.5, 0.1}, 0.0, 1.0},
    {"overdamped", {1.0, 3.0, 0.0}, 0.0, 1.0},
    {"heavily overdamped", {1.0, 40.0, 0.2}, 0.3, 1.0},
    {"adhesive undamped", {-1.0, 0.0, 0.0}, 0.39, -0.6},
    {"adhesive damped", {-2.0, 0.7, -0.3}, 0.2, -0.5},
    {"tiny adhesion with pull-off", {-1e-9, 0.0, 2.0}, 0.1, -1.0},
    {"tiny adhesion, damped", {-1e-9, 0.4, 2.0}, 0.1, -1.0},
    {"free drift damped", {0.0, 0.6, 0.0}, 0.3, -1.0},
    {"free drift with f0", {0.0, 0.6, 0.8}, 0.3, -1.0},
    {"free drift undamped", {0.0, 0.0, 0.0}, 0.3, -1.0},
    {"non-contact ramp", {-0.04, 0.0, -0.04 * 0.5}, -0.5, 1.0},
};
}  // namespace

TEST_CASE("closed form matches the ODE series in every regime", "[oscillator]") {
  for (const Case& c : kCases) {
    const Motion mo(c.o, c.x0, c.v0);
    for (double t : {1e-9, 1e-4, 0.01, 0.2, 0.49, 0.51, 0.9, 1.3, 2.0, 3.7}) {
      if ((2 * c.o.eta + std::sqrt(std::fabs(c.o.w2))) * t > 8) continue;  // series cancels
      const Ref r = series(c.o, c.x0, c.v0, t);
      const Phase ph = mo.at(t);
      INFO(c.regime << " t = " << t);
      // Scale: the size of the motion (|x0| + |v0| t + |x| is O(1) in scaled units).
      const double scale = std::fabs(c.x0) + std::fabs(c.v0) * t + std::fabs((double)r.x);
      CHECK_THAT(ph.x, WithinAbs((double)r.x, 4e-15 * scale));
      const double vscale = std::fabs(c.v0) + std::fabs((double)r.v) + t;
      CHECK_THAT(ph.v, WithinAbs((double)r.v, 4e-15 * vscale));
    }
  }
}

TEST_CASE("heavily overdamped and hyperbolic motions at long times", "[oscillator]") {
  // Two exponentials, x = eq + c+ e^{λ+ t} + c− e^{λ− t}, λ± = −η ± √(η² − w2): far from
  // critical damping this textbook form is well conditioned (long double).
  for (const Oscillator o : {Oscillator{1.0, 40.0, 0.2}, Oscillator{-1.0, 0.0, 0.0}, Oscillator{-2.0, 0.7, -0.3}}) {
    const double x0 = 0.3, v0 = -0.4;
    const long double s = std::sqrt((long double)o.eta * o.eta - o.w2);
    const long double lp = -o.eta + s, lm = -o.eta - s, eq = o.beta / (long double)o.w2;
    const long double cp = (v0 - lm * (x0 - eq)) / (lp - lm), cm = (x0 - eq) - cp;
    const Motion mo(o, x0, v0);
    for (double t : {0.5, 2.0, 7.0, 20.0}) {
      const long double x = eq + cp * std::exp(lp * t) + cm * std::exp(lm * t);
      INFO("w2 = " << o.w2 << " eta = " << o.eta << " t = " << t);
      CHECK_THAT(mo.at(t).x, WithinRel((double)x, 1e-14));
    }
  }
}

TEST_CASE("turning points in closed form", "[oscillator]") {
  // Undamped loading from δ = 0 at unit speed: peak at (π/2)/ω1 = π/2 (model.md §4).
  CHECK_THAT(Motion({1.0, 0.0, 0.0}, 0.0, 1.0).next_turning().t, WithinRel(M_PI / 2, 1e-15));
  // Damped line from rest: the velocity vanishes again after π/ωd, ωd = √(w2 − η²).
  const Zero z = Motion({3.56, 0.3, 1.0}, 1.0, 0.0).next_turning();
  CHECK_THAT(z.t, WithinRel(M_PI / std::sqrt(3.56 - 0.09), 1e-15));
  CHECK(z.direction == +1);  // the line pushes down first (x0 above equilibrium 1/3.56)
  // Damped loading from 0 at speed 1: peak where tan(ωd t) = ωd/η (δ = e^{−ηt} sin(ωd t)/ωd).
  const double wd = std::sqrt(1 - 0.09);
  CHECK_THAT(Motion({1.0, 0.3, 0.0}, 0.0, 1.0).next_turning().t, WithinRel(std::atan2(wd, 0.3) / wd, 1e-15));
  // Overdamped: δ = e^{−ηt} sinh(st)/s peaks where tanh(st) = s/η, s = √(η² − w2).
  const double s = std::sqrt(9.0 - 1.0);
  CHECK_THAT(Motion({1.0, 3.0, 0.0}, 0.0, 1.0).next_turning().t, WithinRel(std::atanh(s / 3.0) / s, 1e-14));
  // Critical: δ = t e^{−ηt} peaks at 1/η.
  CHECK_THAT(Motion({0.25, 0.5, 0.0}, 0.0, 1.0).next_turning().t, WithinRel(2.0, 1e-15));
  // Adhesive branch, k < 0: δ' = v0 cosh(rt) + (δ0 r) sinh(rt) vanishes at tanh(rt) = −v0/(r δ0).
  CHECK_THAT(Motion({-1.0, 0.0, 0.0}, 0.39, -0.2).next_turning().t, WithinRel(std::atanh(0.2 / 0.39), 1e-14));
  // Escapes without turning when −v0 ≥ r δ0; a free undamped drift never turns.
  CHECK(std::isinf(Motion({-1.0, 0.0, 0.0}, 0.39, -0.6).next_turning().t));
  CHECK(std::isinf(Motion({0.0, 0.0, 0.0}, 0.3, -1.0).next_turning().t));
}

// Damped dent (w2 = 0) with a pull-off f below the rounding of η v0 (fit study, seeds 44 and
// 106: f0 = −2^−59 N, η v0 ≈ −0.3): x' = f/(2η) + (v0 − f/(2η)) e^{−2ηt} turns at
// t = log1p(−2η v0/f)/(2η). The slow amplitude a0 + 2η v0 = f was formed as (f − η v0) + η v0,
// which rounds to 0: no turn, and collide threw "unbounded motion on branch free".
TEST_CASE("turning point of the damped dent with a tiny pull-off", "[oscillator]") {
  for (double f : {6.6e-18, 1e-12, 0.3}) {
    const double eta = 0.31, v0 = -0.4;
    INFO("f = " << f);
    const Zero z = Motion({0.0, eta, f}, 0.05, v0).next_turning();
    CHECK_THAT(z.t, WithinRel(std::log1p(-2.0 * eta * v0 / f) / (2.0 * eta), 1e-14));
    CHECK(z.direction == +1);
  }
}

TEST_CASE("a turning point at t = 0 is not the next one", "[oscillator]") {
  // From rest on an undamped line the next turn is half a period later, not at 0.
  const Zero z = Motion({4.0, 0.0, 2.0}, 1.0, 0.0).next_turning();
  CHECK_THAT(z.t, WithinRel(M_PI / 2.0, 1e-15));
  CHECK(std::isinf(Motion({-1.0, 0.3, 1.0}, 0.2, 0.0).next_turning().t));
}

TEST_CASE("settling limit of the final piece", "[oscillator]") {
  CHECK_THAT(Motion({3.56, 0.3, 1.0}, 1.0, 0.0).limit(), WithinRel(1.0 / 3.56, 1e-15));
  // Damped drift in the dent (k = 0, f0 = 0) stops at x0 + v0/(2η) (δ + m* δ'/γ).
  CHECK_THAT(Motion({0.0, 0.6, 0.0}, 0.3, -0.2).limit(), WithinRel(0.3 - 0.2 / 1.2, 1e-15));
  CHECK(Motion({-1.0, 0.0, 0.0}, 0.39, -0.6).limit() == -INFINITY);
}

TEST_CASE("integral of the squared speed", "[oscillator]") {
  // Reference: composite Simpson rule on the series, 4000 intervals.
  auto simpson = [](const Case& c, double t) {
    const int n = 4000;
    long double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const long double v = series(c.o, c.x0, c.v0, t * i / n).v;
      sum += (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2)) * v * v;
    }
    return (double)(sum * t / (3 * n));
  };
  for (const Case& c : kCases) {
    if (c.o.eta == 0.0) continue;
    const Motion mo(c.o, c.x0, c.v0);
    for (double t : {0.3, 1.7}) {
      if ((2 * c.o.eta + std::sqrt(std::fabs(c.o.w2))) * t > 8) continue;  // series cancels
      INFO(c.regime << " t = " << t);
      CHECK_THAT(mo.speed_squared_integral(t), WithinRel(simpson(c, t), 1e-12));
    }
  }
  // Exponential regimes: x' = c+ λ+ e^{λ+ t} + c− λ− e^{λ− t}, squared and integrated exactly.
  for (const Oscillator o : {Oscillator{1.0, 40.0, 0.2}, Oscillator{1.0, 3.0, 0.0}, Oscillator{-2.0, 0.7, -0.3}}) {
    const double x0 = 0.3, v0 = -0.4;
    const long double s = std::sqrt((long double)o.eta * o.eta - o.w2);
    const long double lp = -o.eta + s, lm = -o.eta - s, eq = o.beta / (long double)o.w2;
    const long double cp = (v0 - lm * (x0 - eq)) / (lp - lm), cm = (x0 - eq) - cp;
    auto phi = [](long double l, long double t) { return std::expm1(l * t) / l; };
    for (double t : {0.5, 3.0, 12.0}) {
      const long double ref = cp * cp * lp * lp * phi(2 * lp, t) + 2 * cp * cm * lp * lm * phi(lp + lm, t) +
                              cm * cm * lm * lm * phi(2 * lm, t);
      INFO("w2 = " << o.w2 << " eta = " << o.eta << " t = " << t);
      CHECK_THAT(Motion(o, x0, v0).speed_squared_integral(t), WithinRel((double)ref, 1e-12));
    }
  }
  // To rest from a turning point at distance A of equilibrium: ∫0^∞ x'² = w2 A²/(4η)
  // (the line's potential energy ½ w2 A² dissipated by 2η ∫ x'²).
  const Motion rest({3.56, 0.3, 3.56 * 0.25}, 1.0, 0.0);
  CHECK_THAT(rest.speed_squared_integral_to_rest(), WithinRel(3.56 * 0.75 * 0.75 / 1.2, 1e-14));
  // Damped drift: ∫0^∞ v0² e^{−4ηt} = v0²/(4η).
  CHECK_THAT(Motion({0.0, 0.6, 0.0}, 0.3, -0.2).speed_squared_integral_to_rest(), WithinRel(0.04 / 2.4, 1e-15));
}
