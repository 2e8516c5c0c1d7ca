#pragma once
// The multi-fidelity search of a dt-aware fit (docs/fit.md "dt-aware fit"): a global search on
// the continuum law (cheap and exact), whose best distinct basins become the starts of the
// replay's polish beside the replay's own global stage. Never prints.
#include <vector>

#include "fit/optimizer.hpp"
#include "fit/problem.hpp"

namespace luding::fit {

struct ContinuumBasins {
  std::vector<LocalMinimum> basins;  // distinct minima of the continuum search, best first
  bool agreed = false;               // two independent continuum global rounds ended at the best
  long evaluations = 0;
  std::string error;  // the continuum search failed (its message); the replay then searches alone
};

// The problem with the continuum residuals (Problem::continuum, plus the Hertz prior) in place of
// the replay's; `p` must have them.
Problem continuum_problem(const Problem& p);

// The continuum search with the options' seed and the default budget of the continuum problem.
ContinuumBasins continuum_basins(const Problem& p, const OptimizerOptions& o, std::size_t max_basins = 3);

// Options for the replay stage: the basins as starts, a short own global stage, no further
// restarts (the continuum did the global search), and the default budget bounded by the cost
// model (replay_budget).
OptimizerOptions replay_options(const Evaluator& e, const OptimizerOptions& o, const ContinuumBasins& c);

// What costs `seconds` nominal CPU (Residual::nominal_seconds, times `scale`), in
// [min(floor, default_budget), default_budget].
long replay_budget(const Evaluator& e, double seconds = 1.5, long floor = 300, double scale = 1.0);

// One entry per replay chain from a basin or from the replay's global best.
std::vector<Basin> basin_report(const Evaluator& e, const OptimizerSummary& s, const ContinuumBasins& c);

}  // namespace luding::fit
