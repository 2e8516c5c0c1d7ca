#pragma once
// Everything the work-precision program measures, and the analysis of it (summary.cpp), before it
// is written out (report.cpp, plot.cpp).
#include <optional>
#include <string>
#include <vector>

#include "cases.hpp"
#include "measure.hpp"
#include "reference.hpp"

namespace luding::bench {

struct Options {
  bool quick = false;  // smoke mode: 2 cases, 2 steppers, 2 tolerances, tiny batches
  std::string out_dir = ".";
  TimingOptions timing;
  bool grid = true;             // the v0 × kp/k1 cost grid
  bool extended = true;         // Verlet N = 3e4 .. 1e6 for the equal-accuracy check
  double budget_seconds = 1.0;  // per collision: slower points end their method's series
  bool cpu_metric = true;       // cost = thread CPU time (false: wall time), both are recorded
};

struct CaseResult {
  Case c;
  std::string ref_method;  // "exact", or the GSL reference of the oblique case
  model::CollisionResult ref;
  std::optional<ClosedForm> closed;
  Errors exact_vs_closed;  // meaningful when `closed`
  std::vector<Point> points;
};

// Cost grid: impact velocity × kp/k1 for the adhesive case (kc/k1 = 0.5, undamped).
struct GridPoint {
  double v0 = 0.0, kp_ratio = 0.0;
  std::string method;
  double param = 0.0;
  bool stuck = false;
  long events = 0;
  Point point;
};

// One method / parameter over the head-on cases (and the oblique one for GSL).
struct Aggregate {
  std::string method;
  double param = 0.0;
  int cases = 0;           // head-on cases that ran
  bool complete = false;   // every head-on case ran without failure
  int failures = 0;        // cases (oblique included) where the method threw (not: skipped)
  double time_mean = 0.0;  // mean over head-on cases of the per-collision time [s]
  double time_max = 0.0;
  double err_max = 0.0;       // max over head-on cases of the combined error
  double err_e_max = 0.0;     // max over head-on cases of the e_n error
  double err_oblique = -1.0;  // combined error on the oblique case (GSL; −1: not run)
  double time_oblique = 0.0;
};

struct EqualAccuracy {
  std::string case_name;
  double target = 1e-8;
  double gsl_time = 0.0;  // cheapest GSL point with combined error ≤ target
  std::string gsl_method;
  double gsl_tol = 0.0;
  double verlet_time = 0.0;  // Verlet cost at that error, log-log interpolated in N
  double verlet_n = 0.0;
  bool verlet_extrapolated = false;
  double ratio = 0.0;  // verlet_time / gsl_time
};

// The cost targets per case: exact and the default GSL configuration (rk8pd, 1e-10 /
// 1e-14) against Verlet at t_c/50. NaN where a point is missing or failed.
struct CaseCosts {
  std::string case_name;
  double exact = 0.0 / 0.0, gsl = 0.0 / 0.0, verlet50 = 0.0 / 0.0;  // seconds per collision
  double gsl_err_e = 0.0 / 0.0, gsl_err = 0.0 / 0.0, verlet50_err = 0.0 / 0.0;
};

struct Recommendation {
  double target = 0.0;  // required combined error over all cases (head-on + oblique)
  std::string stepper;
  double rel_tol = 0.0;
  double time_mean = 0.0;
  std::vector<std::pair<std::string, std::pair<double, double>>> per_stepper;  // (tol, time)
};

struct Summary {
  bool cpu_metric = true;  // which Timing the costs below are (Timing::cost)
  std::vector<Aggregate> aggregates;
  std::vector<EqualAccuracy> equal_accuracy;
  std::vector<CaseCosts> case_costs;
  std::vector<Recommendation> recommendations;
  double exact_err_closed = 0.0;  // max combined error of exact vs closed forms
  double grid_spread_exact = 0.0, grid_spread_gsl = 0.0, grid_spread_verlet = 0.0;  // max/min time
};

// The cost grid: v0 = 1e-6 .. 1e2 m/s × kp/k1 = 1.001 .. 1e4 for exact, default GSL, Verlet t_c/50.
std::vector<GridPoint> run_grid(const Options& o);

Summary summarize(const std::vector<CaseResult>& cases, const std::vector<GridPoint>& grid, bool cpu_metric);

}  // namespace luding::bench
