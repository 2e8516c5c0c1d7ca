// Level crossings on a monotone piece (docs/exact-solver.md "Events", item 3): in closed form
// when the piece is undamped, else by the bracketed Halley iteration of roots.hpp started from a
// closed-form estimate. Every function returns its crossing (time, state, evaluations) as a value.
#include "crossing.hpp"

#include <stdexcept>

#include "model/switching.hpp"
#include "roots.hpp"

namespace luding::analytic::detail {

namespace {
// Doublings of t1 that span every double from the smallest subnormal (2^−1074) to overflow
// (2^1024): past them t1 is infinite, so a crossing not bracketed by then does not exist.
constexpr int kMaxDoublings = 1074 + 1024 + 2;

Crossing final_crossing(const Motion& mo, double level, int dir, double s0, long& evals);
Crossing crossing(const Motion& mo, double level, int dir, double s0, double t1, double s1, long& evals,
                  double start = NAN);
Crossing carried(const Motion& mo, Crossing from, double t, double accel);
Crossing undamped_crossing(const Motion& mo, double level, int dir, double tau);
Phase tanh_crossing(const Motion& mo, double d, double y, double ve);
double first_guess(const Motion& mo, double level, int dir, double t1, double s1);
}  // namespace

// Crossing of x = level in direction dir on the monotone piece [0, tau]. A guard that starts
// (within rounding) on its level only fires when the piece moves through it in its direction.
Crossing crossing_ahead(const Motion& mo, double level, int dir, double s0, double tau, const Phase& end, long& evals) {
  if (!std::isfinite(tau)) return final_crossing(mo, level, dir, s0, evals);
  const double s1 = dir * (end.x - level);
  if (s1 < 0.0) return {};
  if (mo.oscillator().eta == 0.0) {
    const Crossing c = undamped_crossing(mo, level, dir, tau);
    if (!std::isnan(c.t)) return c;
  }
  return crossing(mo, level, dir, s0, tau, s1, evals);
}

namespace {

// The level on a final piece (no turning point ahead), which settles at mo.limit(): no
// crossing when that stops short of the level, or reaches it only asymptotically (e.g. an
// overdamped line creeping to δ0 = δmin, kc = 0).
Crossing final_crossing(const Motion& mo, double level, int dir, double s0, long& evals) {
  const double lim = mo.limit();
  if (std::isfinite(lim) && !(dir * (lim - level) > model::level_tolerance(level, lim))) {
    return {};
  }
  if (mo.oscillator().eta == 0.0) {
    const Crossing c = undamped_crossing(mo, level, dir, INFINITY);
    if (!std::isnan(c.t)) return c;
  }
  // Bracket by doubling t from just beyond the closed-form estimate (exact for a free drift, so
  // then the first end is already past the root by 1e-12 and the root takes one more evaluation).
  const double g = first_guess(mo, level, dir, INFINITY, 0.0);
  double t1 = g > 0.0 && std::isfinite(g) ? g * (1.0 + 1e-12) : 1.0;
  for (int i = 0; i < kMaxDoublings; ++i, t1 *= 2.0) {
    const Phase e1 = mo.at(t1);
    const double s1 = dir * (e1.x - level);
    ++evals;
    if (s1 < 0.0) continue;
    // t1 is past the root: when the estimate was exact (free drift), by ~1e-12 t1, and the
    // Halley step back from t1 is the root; otherwise it starts the iteration.
    const double a1 = mo.accel(e1);
    const Jet f{s1, dir * e1.v, dir * a1, dir * mo.jerk(e1, a1)};
    const double step = halley_step(f), t = t1 - step;
    if (t > 0.0 && converged_step(f, step, t, kTinyStep * t1)) {
      return carried(mo, {t1, e1, true}, t, a1);
    }
    return crossing(mo, level, dir, s0, t1, s1, evals, t);
  }
  throw std::runtime_error("luding::analytic::collide: no bracket for a level crossing");
}

// Undamped (η = 0) the crossing has a closed form, from energy and the half-angle substitution
// (model.md §4, the branch motion x'' = f − w2 (x − x0) with f = x''(0)): over Δ = level − x0
//   v² = v0² + 2 f Δ − w2 Δ²,   y = r Δ/(v0 + v)  (r = √|w2|, v of the sign dir),
// and y = tan(ψ/2) (w2 > 0), tanh(ψ/2) (w2 < 0) with ψ = r t, or t = 2Δ/(v0 + v) (w2 = 0).
// The speed there is taken from ψ, v0 cos ψ + (f/r) sin ψ (resp. cosh, sinh; v0 + f t), which
// keeps its absolute accuracy ε |v0| near a turning point, where v from v² would not. Every
// difference is taken from x0, so a crossing soon after the start is as accurate as the start.
// w2 < 0 far from a turn is the opposite case (tanh_crossing). Returns NaN where the formula
// does not apply (then the root finder decides).
Crossing undamped_crossing(const Motion& mo, double level, int dir, double tau) {
  const double w2 = mo.oscillator().w2, r = mo.shape().r(), v0 = mo.v0(), f = mo.a0();
  const double d = level - mo.x0();
  const double v2 = v0 * v0 + d * (2.0 * f - w2 * d);
  const double ve = dir * std::sqrt(std::fmax(v2, 0.0)), den = v0 + ve;  // ve: v from energy
  if (!(dir * den >= 0.0)) return {NAN, {}, false};
  double t = NAN, v = NAN;
  if (w2 == 0.0) {
    t = 2.0 * d / den;
    v = v0 + f * t;
  } else {
    const double y = r * d / den, y2 = y * y;  // y ≥ 0; +∞ when v0 = v = 0 (w2 > 0: ψ = π)
    if (w2 > 0.0) {
      t = 2.0 * std::atan(y) / r;
      v = std::isinf(y) ? -v0 : (v0 * (1.0 - y2) + 2.0 * y * f / r) / (1.0 + y2);
    } else {
      const Phase h = tanh_crossing(mo, d, y, ve);
      t = h.x, v = h.v;
    }
  }
  if (!(t > 0.0 && t <= tau)) return {NAN, {}, false};
  return {t, {level, v}, true};
}

// w2 = −r² < 0 (undamped_crossing; y = tanh(ψ/2) ≥ 0, ve = the speed from energy): returns
// {t, v}, t NaN where no formula applies. The angle form amplifies rounding (of y too) by
// 1/(1 − y²) ≈ e^ψ/4, the energy form by (v0² + |2fΔ| + r²Δ²)/v²: the speed is taken from the
// better one (from the angle, an excursion ψ ≈ 18 into a non-contact range lost 1e-8 of its
// energy), compared without division, and only once y > 1/2 (below, the angle form is within
// 4/3 of its own conditioning). Where the energy wins, so does the time: the growing mode
// p = x' + r (x − x0) + f/r obeys p' = r p, so e^ψ = p/p0 at the level, no 1 − y to cancel.
Phase tanh_crossing(const Motion& mo, double d, double y, double ve) {
  const double r = mo.shape().r(), v0 = mo.v0(), f = mo.a0(), fr = f / r, y2 = y * y;
  const double c = 1.0 - y2, av = std::fabs(ve);
  const auto angle_better = [&] {  // both amplifications times ve² (1 − y²)
    const double energy = (v0 * v0 + std::fabs(2.0 * f * d) + r * r * d * d) * c;
    return energy >= av * (std::fabs(v0) * (1.0 + y2) + 2.0 * y * std::fabs(fr) + 2.0 * y2 * av);
  };
  if (y <= 0.5 || (c > 0.0 && angle_better())) {
    return {std::log1p(2.0 * y / (1.0 - y)) / r,  // 2 atanh(y)/r
            (v0 * (1.0 + y2) + 2.0 * y * f / r) / c};
  }
  const double e = (ve + r * d + fr) / (v0 + fr);  // e^ψ
  return {e > 1.0 && std::isfinite(e) ? std::log(e) / r : NAN, ve};
}

// First guess of the crossing of x = level (the start of the root finder where the closed form
// of undamped_crossing does not apply). On an oscillating piece ending at its turning point t1:
// the undamped half cosine x = eq + (x(t1) − eq) cos(ωd (t − t1)) (s1 = dir (x(t1) − level)).
// Otherwise a quadratic in z, below; NaN when it never reaches the level.
double first_guess(const Motion& mo, double level, int dir, double t1, double s1) {
  const Oscillator& o = mo.oscillator();
  if (mo.shape().trig()) {
    const double eq = o.beta / o.w2, amp = dir * s1 + level - eq;  // x(t1) − eq
    const double c = std::fmax(-1.0, std::fmin(1.0, (level - eq) / amp));
    return t1 - std::acos(c) / mo.shape().r();
  }
  // Undamped, w2 = −r² ≤ 0: x = x0 + v0 sinh(rt)/r + x''(0) (cosh(rt) − 1)/r² is, in
  // z = (e^{rt} − 1)/r, the quadratic a z² + b z + c = 0 below (exact; r = 0: the parabola in
  // z = t). Damped: its r = 0 form, the Taylor parabola. The crossing is the smallest z > 0.
  const double r = o.eta == 0.0 ? mo.shape().r() : 0.0;
  const double c = mo.x0() - level, a = 0.5 * (mo.a0() + mo.v0() * r), b = mo.v0() + r * c;
  double z = NAN;
  if (a == 0.0) {
    z = b != 0.0 ? -c / b : NAN;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (!(disc >= 0.0)) return NAN;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
    const double z1 = q / a, z2 = q != 0.0 ? c / q : NAN;
    z = std::fmin(z1, z2) > 0.0 ? std::fmin(z1, z2) : std::fmax(z1, z2);
  }
  return r > 0.0 ? std::log1p(r * z) / r : z;
}

// The root of the bracket [0, t1] (s0 < 0 ≤ s1), from `start` or the first guess; the state at
// the root is the last one evaluated, or carried from it when that close (carried).
Crossing crossing(const Motion& mo, double level, int dir, double s0, double t1, double s1, long& evals, double start) {
  const double guess = std::isnan(start) ? first_guess(mo, level, dir, t1, s1) : start;
  double a = NAN;  // x'' at `last` (NaN: nothing evaluated here)
  Crossing last{NAN, {}, true};
  auto fn = [&](double t) {
    const Phase ph = mo.at(t);
    a = mo.accel(ph);
    last.t = t;
    last.at = ph;
    return Jet{dir * (ph.x - level), dir * ph.v, dir * a, dir * mo.jerk(ph, a)};
  };
  const double t = increasing_root(fn, 0.0, s0, t1, s1, evals, guess);
  if (!std::isnan(a) && std::fabs(t - last.t) <= kTinyStep * t1) return carried(mo, last, t, a);
  return {t, last.at, last.t == t};
}

// A root returned unevaluated lies within kTinyStep of its piece from the state `from`
// (x'' = accel there): carry the state over by Taylor to third order (x''' and x'''' from the
// ODE), exact to ~1e-19 of the motion's size.
Crossing carried(const Motion& mo, Crossing from, double t, double accel) {
  const double h = t - from.t;
  if (h == 0.0) return from;
  const Phase& p = from.at;
  const double j = mo.jerk(p, accel), s = mo.snap(accel, j);
  return {
      t, {p.x + h * (p.v + h * (0.5 * accel + h * j / 6.0)), p.v + h * (accel + h * (0.5 * j + h * s / 6.0))}, true};
}

}  // namespace

}  // namespace luding::analytic::detail
