#pragma once
// One point of the work-precision benchmark: a solver configuration run on one case, timed
// (timing.hpp) and compared with the reference (reference.hpp).
#include <string>
#include <vector>

#include "cases.hpp"
#include "engine/collide.hpp"
#include "reference.hpp"
#include "timing.hpp"

namespace luding::bench {

struct Run {
  std::string method;  // exact | verlet | a GSL stepper
  double param = 0.0;  // GSL: rel_tol; Verlet: N (dt = t_c/N); exact: 0
  engine::SolverConfig config;
  bool extended = false;  // Verlet beyond N = 1e4 (only for the equal-accuracy check)
};

struct Point {
  Run run;
  Timing time;
  Errors err;
  long steps = 0, rhs_evaluations = 0, events = 0;
  double first_call_seconds = 0.0;  // the untimed first run (also when it failed)
  std::string failure;              // exception text, or "skipped: ..." (then time and err are meaningless)
  bool ok() const { return failure.empty(); }
};

// The runs of the benchmark for one case: exact, every GSL stepper over `tolerances`
// (abs_tol = abs_ratio × rel_tol), Verlet over `verlet_n` (+ `verlet_extended`); head-on only
// for exact and Verlet.
struct RunPlan {
  std::vector<std::string> steppers;
  std::vector<double> tolerances;
  double abs_ratio = 1e-4;  // the ratio of the SolverConfig defaults, 1e-14 / 1e-10
  std::vector<double> verlet_n, verlet_extended;
};
std::vector<Run> plan_runs(const RunPlan& plan, bool head_on);

// Runs r once for the errors, then times it. Exceptions become Point::failure.
Point measure(const Case& c, const Run& r, const model::CollisionResult& ref, const TimingOptions& t);

// engine::SolverConfig for a method / parameter.
engine::SolverConfig gsl_config(const std::string& stepper, double rel_tol, double abs_tol);
engine::SolverConfig verlet_config(double n);
engine::SolverConfig exact_config();

}  // namespace luding::bench
