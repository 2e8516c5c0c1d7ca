#pragma once
// Bracketed root of a monotone function: safeguarded Halley/Newton with bisection fallback.
// Every level crossing of the exact solver lies on a monotone piece between turning points, so
// a bracket always exists and the iteration converges to machine precision in time. The closed
// form gives f, f' and f'' at the cost of one evaluation, so the step is Halley's (cubic).
#include <cfloat>
#include <cmath>

namespace luding::analytic {

struct Jet {
  double value = 0.0, slope = 0.0, curvature = 0.0;
  double third = NAN;  // f''' when known: bounds the error of a Halley step (converged_step)
};

// Largest step, relative to the initial bracket, that increasing_root may apply without
// evaluating its result: a state extrapolated over it by Taylor to third order errs by
// ~(π kTinyStep)⁴ ≈ 1e-19 of the motion's size (a piece is at most half a period long).
constexpr double kTinyStep = 1e-5;

// The Halley step at a point where f has the jet f (Newton where Halley's correction is not a
// refinement; INFINITY where f' ≤ 0).
inline double halley_step(const Jet& f) {
  if (!(f.slope > 0.0)) return INFINITY;
  double step = f.value / f.slope;  // Newton
  const double halley = 1.0 - 0.5 * step * f.curvature / f.slope;
  if (halley > 0.5 && halley < 2.0) step /= halley;  // Halley, when it refines
  return step;
}

// True when t − step is the root to rounding: the step is at most `tiny` and the error left
// after it is below 1/2 ulp of t − step — Halley's |f''²/(4f'²) − f'''/(6f')| |step|³ where
// f''' is known and the step was Halley's, else Newton's |f''/(2f')| step².
inline bool converged_step(const Jet& f, double step, double next, double tiny) {
  if (!(std::fabs(step) <= tiny) || !(f.slope > 0.0)) return false;
  const double c = f.curvature / f.slope, halley = 1.0 - 0.5 * (f.value / f.slope) * c;
  const double ulp = 0.5 * DBL_EPSILON * std::fabs(next);
  if (!std::isnan(f.third) && halley > 0.5 && halley < 2.0) {
    return std::fabs(0.25 * c * c - f.third / (6.0 * f.slope)) * std::fabs(step * step * step) <= ulp;
  }
  return 0.5 * std::fabs(c) * step * step <= ulp;
}

// Root of an increasing f on [a, b] with f(a) = fa < 0 ≤ fb = f(b); fn(t) → Jet of f at t.
// `start`: a first guess (regula falsi when it is not inside the bracket). Returns the last
// point evaluated (within 2 ulp of the root), so that the caller may keep its evaluation — or,
// when the last Halley step from it is tiny (≤ kTinyStep of the bracket) and the error bound
// after it is below 1/2 ulp (converged_step), that corrected point without evaluating it (the
// caller extrapolates its state by at most kTinyStep of the bracket).
// `evals` counts the evaluations of fn.
template <class Fn>
double increasing_root(Fn&& fn, double a, double fa, double b, double fb, long& evals, double start = NAN) {
  if (fb == 0.0) return b;
  double t = start;
  if (!(t > a && t < b)) t = a - fa * (b - a) / (fb - fa);  // regula falsi start
  if (!(t > a && t < b)) t = 0.5 * (a + b);
  double step_old = b - a;
  const double tiny = kTinyStep * (b - a);
  for (int i = 0; i < 400; ++i) {
    const Jet f = fn(t);
    ++evals;
    if (f.value == 0.0) return t;
    (f.value < 0.0 ? a : b) = t;
    const double step = halley_step(f);
    if (std::fabs(step) <= 2.0 * DBL_EPSILON * std::fabs(t) + DBL_MIN) return t;
    double next = t - step;
    if (next > a && next < b && converged_step(f, step, next, tiny)) {
      return next;  // evaluating next would only confirm it
    }
    // The step only while it stays inside the bracket and keeps shrinking fast enough.
    if (!(next > a && next < b) || std::fabs(step) > 0.5 * step_old) next = 0.5 * (a + b);
    step_old = std::fabs(next - t);
    if (b - a <= 2.0 * DBL_EPSILON * std::fmax(std::fabs(a), std::fabs(b)) + DBL_MIN) return next;
    t = next;
  }
  return t;
}

}  // namespace luding::analytic
