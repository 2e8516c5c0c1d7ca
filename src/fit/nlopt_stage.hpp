#pragma once
// One NLopt run on the unit cube (internal to fit/): the table of algorithms, the pipeline
// parser, and the trampoline that keeps exceptions out of NLopt's C callback (numerics.md).
#include <exception>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fit/optimizer.hpp"
#include "fit/problem.hpp"

namespace luding::fit::detail {

struct Stage {
  const char* name;        // "crs2", "bobyqa", ...
  const char* nlopt_name;  // "GN_CRS2_LM", ...
  int algorithm;           // nlopt::algorithm
  bool global;
};

struct Pipeline {
  std::vector<Stage> global, local;
};

// "auto" or stages joined by '+'; throws std::invalid_argument naming optimizer.algorithm.
Pipeline parse_pipeline(const std::string& spec);
const Stage& stage_named(const char* name);

// Carries the objective into NLopt; no exception crosses it.
struct Trampoline {
  Evaluator* eval = nullptr;
  void* opt = nullptr;  // the running nlopt::opt (force_stop on error)
  std::exception_ptr error;
  std::vector<std::pair<double, std::vector<double>>>* record = nullptr;  // global stage points
  std::function<void()> progress;
  double seconds_left = 0.0;  // > 0: the stage's wall-time bound (OptimizerOptions::max_seconds)
};

// Runs one stage from u with at most `budget` evaluations; local stages stop at step `xtol`.
// roundoff_limited and forced stops are statuses; an exception of the objective is rethrown.
StageReport run_stage(Evaluator& e, const Stage& stage, std::vector<double> u, long budget, double xtol,
                      const OptimizerOptions& o, Trampoline& t);

// Good global points far apart (∞-norm > 0.1 in the unit cube) from each other and from `taken`.
std::vector<std::vector<double>> distinct_candidates(std::vector<std::pair<double, std::vector<double>>> pts,
                                                     std::vector<std::vector<double>> taken, std::size_t want);

// Halton point `index` (bases 2, 3, 5, ...): deterministic, low-discrepancy restart points.
std::vector<double> halton(std::size_t dim, unsigned long index);

}  // namespace luding::fit::detail
