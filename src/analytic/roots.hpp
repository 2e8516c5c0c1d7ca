#pragma once
// Bracketed root of a monotone function: safeguarded Newton with bisection fallback (rtsafe).
// Every level crossing of the exact solver lies on a monotone piece between turning points, so
// a bracket always exists and the iteration converges to machine precision in time.
#include <cfloat>
#include <cmath>

namespace luding::analytic {

struct ValueSlope {
  double value = 0.0, slope = 0.0;
};

// Root of an increasing f on [a, b] with f(a) = fa < 0 ≤ fb = f(b); fn(t) → {f(t), f'(t)}.
// `evals` counts the evaluations of fn.
template <class Fn>
double increasing_root(Fn&& fn, double a, double fa, double b, double fb, long& evals) {
  if (fb == 0.0) return b;
  double t = a - fa * (b - a) / (fb - fa);  // regula falsi start
  if (!(t > a && t < b)) t = 0.5 * (a + b);
  double step_old = b - a;
  for (int i = 0; i < 400; ++i) {
    const ValueSlope f = fn(t);
    ++evals;
    if (f.value == 0.0) return t;
    (f.value < 0.0 ? a : b) = t;
    const double newton = f.slope > 0.0 ? f.value / f.slope : INFINITY;
    if (std::fabs(newton) <= 2.0 * DBL_EPSILON * std::fabs(t) + DBL_MIN) return t - newton;
    double next = t - newton;
    // Newton only while it stays inside the bracket and keeps shrinking fast enough.
    if (!(next > a && next < b) || std::fabs(newton) > 0.5 * step_old) next = 0.5 * (a + b);
    step_old = std::fabs(next - t);
    if (b - a <= 2.0 * DBL_EPSILON * std::fmax(std::fabs(a), std::fabs(b)) + DBL_MIN) return next;
    t = next;
  }
  return t;
}

}  // namespace luding::analytic
