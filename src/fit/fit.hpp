#pragma once
// One calibration run (docs/fit.md): reachability check, optimisation, uncertainty,
// identifiability and the other warnings, derived quantities. Never prints.
#include <string>
#include <vector>

#include "fit/diagnostics.hpp"
#include "fit/optimizer.hpp"
#include "fit/problem.hpp"
#include "fit/profile.hpp"
#include "fit/uncertainty.hpp"

namespace luding::fit {

struct FitOptions {
  OptimizerOptions optimizer;
  UncertaintyOptions uncertainty;
  ProfileOptions profile;
};

struct ResidualReport {
  Datum datum;
  double model = NAN;     // NaN: undefined (a contact time of a pair that sticks)
  double weighted = NAN;  // (model − measured)/σ as it enters the objective
  std::string method;     // engine used ("" when none)
};

struct FitResult {
  std::vector<Param> params;
  std::vector<double> values;                     // fitted, physical units, in `params` order
  std::vector<std::pair<double, double>> bounds;  // as fitted (derived ones filled in)
  double k1_hertz = NAN;                          // eq. (1) for the bodies (NaN: no material given)
  model::LawParams law;                           // complete fitted parameter set
  bool converged = false;
  double objective = NAN;  // Σ ((model − measured)/σ)²
  long evaluations = 0;    // objective calls by the optimizer
  std::vector<ResidualReport> residuals;
  Uncertainty uncertainty;
  Profiles profiles;  // one interval per free parameter, with its kind
  std::vector<std::string> warnings;
  OptimizerSummary optimizer;
  std::vector<std::string> methods;  // distinct engines of the forward model
  double delta_star = NAN;           // eq. (2) at the fitted parameters
  double contact_time_kp = NAN;      // t_c = π √(m*/kp) (needs Problem::m_eff)
  double dem_time_step = NAN;        // t_c / 50 (model.md §6)
};

// Bounded replay work (docs/fit.md "dt-aware fit"), applied by fit() and, pair by pair, by
// joint_problem (fit/joint.hpp): bounds of p that allow a replay more than
// p.replay_work.max_steps steps per contact are narrowed (free.k1's lower bound, p.max_kp_ratio),
// and each narrowing is returned as a note; no-op without a replay (replay_work.m_eff NaN).
// Throws std::invalid_argument naming free.k1 when no k1 within its bounds is admissible.
std::vector<std::string> bound_replay_work(Problem& p);

// Throws std::invalid_argument for a malformed problem (bounds, kp > k1 impossible) or
// algorithm, EvaluationError when the forward model fails.
FitResult fit(const Problem& p, const FitOptions& o);

}  // namespace luding::fit
