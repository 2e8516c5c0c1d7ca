#pragma once
// Honest intervals (docs/fit.md "Intervals"): the linearised ±σ where it can be trusted, a
// profile likelihood where it cannot (a bound active or within 2σ, a strongly non-linear χ², a
// near-degenerate direction). Each interval says which kind it is.
#include <string>
#include <vector>

#include "fit/problem.hpp"
#include "fit/uncertainty.hpp"

namespace luding::fit {

// Which interval it is: the linearised ±σ, a profile likelihood, or none (no finite σ).
enum class IntervalKind { linearised, profile, undetermined };
// Its name in the result (`interval_kind`, docs/fit.md "Intervals").
constexpr const char* interval_kind_name(IntervalKind k) {
  return k == IntervalKind::linearised ? "linearised" : k == IntervalKind::profile ? "profile" : "undetermined";
}

struct Interval {
  IntervalKind kind = IntervalKind::linearised;
  std::string reason;                       // why a profile: "bound", "non-linear", "degenerate" ("" for linearised)
  double lo = NAN, hi = NAN;                // 1σ: Δχ² = s (s = reduced χ² when the covariance is scaled)
  double lo_2sigma = NAN, hi_2sigma = NAN;  // Δχ² = 4 s
  bool lo_at_bound = false, hi_at_bound = false;  // the profile stays below Δχ² up to the bound
};

struct ProfileOptions {
  long max_evaluations = 8000;          // over all profiles
  double nonlinear_ratio = 2.0;         // Δχ² at the linear 1σ point off by more than this factor
  double nonlinear_ratio_2sigma = 1.5;  // ... or at the linear 2σ point by more than this one
};

struct Profiles {
  std::vector<Interval> intervals;  // in the Evaluator's parameter order, physical units
  long evaluations = 0;
  // A profile step found a lower objective than the optimum it started from (by more than
  // 1e-6 + 1e-9 χ²): the best such point (unit cube) and its objective; empty when none.
  std::vector<double> lower_u;
  double lower_objective = NAN;
};

// Throws EvaluationError when a residual throws.
Profiles intervals(const Evaluator& e, const std::vector<double>& u, const Uncertainty& unc,
                   const ProfileOptions& o = {});

}  // namespace luding::fit
