#pragma once
// Minimisation of an Evaluator's objective with NLopt (docs/fit.md "Optimizer"): an optional
// global stage on the unit cube, then local polishes from several starts. Never prints;
// progress goes through OptimizerOptions::progress.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "fit/problem.hpp"

namespace luding::fit {

struct Progress {
  std::string stage;     // e.g. "global GN_DIRECT_L", "local LN_SBPLX from start"
  long evaluations = 0;  // objective calls so far (all stages)
  double best = 0.0;     // best feasible objective so far
};

struct LocalMinimum {
  std::string origin;
  std::vector<double> u;  // unit cube
  double objective = 0.0;
};

struct OptimizerOptions {
  // "auto", or stages joined by '+': an optional global stage (direct_l, direct_l_rand, direct,
  // crs2, mlsl_lds, isres, esch) followed by local ones (sbplx, bobyqa, neldermead, cobyla,
  // praxis) run in sequence from every start, e.g. "direct_l+sbplx", "crs2+bobyqa", "sbplx".
  std::string algorithm = "auto";
  long max_evaluations = 0;                       // objective calls over all stages (0: default_budget())
  double max_seconds = 0.0;                       // wall-time bound (0: none; a bound trades reproducibility)
  int agree_restarts = 8;                         // more local searches until two independent minima agree
  double extend_factor = 3.0;                     // default budget only: grows up to this factor while the best χ²
                                                  // is implausible or no two minima agree (docs/fit.md)
  double extend_cpu_seconds = 2.0;                // ... if that costs at most this much more (nominal)
  unsigned seed = 1;                              // nlopt::srand before every stochastic stage
  double global_fraction = 0.3;                   // share of the budget for the global stage
  int population_per_dim = 40;                    // global population 40 (n + 1) (0: NLopt's default, 10 (n + 1))
  int starts = 3;                                 // local starts: global best, the given start, other minima
  double xtol = 1e-10;                            // last local stage's stop: step in unit-cube coordinates
  double polish_xtol = 1e-6;                      // earlier local stages (they only have to reach the basin)
  double primary_share = 2.0 / 3.0;               // of the local budget for the first start (global best)
  int restarts = 10;                              // more local searches while the best χ² is implausibly high
  bool repolish = true;                           // then Nelder–Mead + the last local stage from the best point
  double repolish_share = 0.15;                   // of the budget left after the global stage, kept for it
  int global_rounds = 5;                          // default budget: up to this many independent global stages
                                                  // (other seeds) while χ² is implausible or no two minima agree,
                                                  // if each costs at most extend_cpu_seconds (nominal)
  double confirm_tolerance = 0.0;                 // Δχ² within which a stage that met its tolerance confirms the
                                                  // best point (besides 1e-9 relative; a replay: 0.01, its e(v)
                                                  // has steps of ~1e-4 between start phases)
  bool skip_global = false;                       // local stages only (a re-polish from `basins`)
  // Starts from a cheaper model of the same problem (the continuum law for a DEM replay fit,
  // fit.cpp): polished by the last local stage first; the global best and `start` follow.
  std::vector<LocalMinimum> basins;
  std::function<void(const Progress&)> progress;  // optional
};

// Default budget: 250 n² (4000 for n = 4, 9000 for n = 6), at least 4000, capped so that a run
// costs ≤ 1 s at a nominal 3 µs per collision datum and 1 µs per other datum (deterministic: a
// cost model, not a clock), but at least min(1000, what costs 10 s) and 10.
long default_budget(std::size_t free_parameters, std::size_t collision_data, std::size_t other_data);

// The pipeline "auto" stands for (chosen by the robustness study in docs/fit.md).
std::string auto_algorithm();

struct StageReport {
  std::string role;       // "global" or "local"
  std::string algorithm;  // NLopt name, e.g. "GN_DIRECT_L"
  std::string origin;     // local: "global_best", "start", "candidate_2", ...
  long evaluations = 0;
  std::string status;      // "xtol_reached", "maxeval_reached", "roundoff_limited", ...
  double objective = 0.0;  // best value this stage returned
  std::vector<double> u;   // where it ended (unit cube)
};

// One basin of a multi-fidelity fit (docs/fit.md "dt-aware fit"): where the continuum search
// ended and what the replay polish from there reached.
struct Basin {
  std::string origin;                // "continuum_1", ... or "replay_global"
  std::vector<double> values;        // physical, where the replay polish ended
  double continuum_objective = NAN;  // χ² of the continuum law at its minimum (NaN: replay's own)
  double objective = NAN;            // χ² of the replay after the polish
};

struct OptimizerSummary {
  std::string algorithm;  // resolved pipeline, e.g. "direct_l+sbplx+bobyqa"
  std::vector<StageReport> stages;
  std::vector<LocalMinimum> minima;  // end of the local chain from each start
  std::vector<double> u_best;        // best feasible point seen (empty if none)
  double objective = 0.0;
  long evaluations = 0;
  long max_evaluations = 0;  // the budget used (default_budget() resolved, extension included)
  bool extended = false;     // the default budget was extended (extend_factor)
  bool agreed = false;       // two independent local searches ended at the best objective
  bool rounds_agreed = false;  // two independent global rounds (seeds) ended there
  bool timed_out = false;    // max_seconds reached
  bool converged = false;    // a local stage met its tolerance at the best point, and (when χ² is
                             // implausible) two independent searches ended there, and no basin or
                             // profile excursion found a lower χ² (fit.cpp)
  std::string not_converged;  // why converged is false ("" when it is true)
  int global_rounds = 0;      // independent global stages run
  std::vector<Basin> basins;  // multi-fidelity fits: every basin polished (fit.cpp)
  std::string status;        // that stage's status
  double seconds = 0.0;
};

// Throws std::invalid_argument for an unknown algorithm; rethrows what the objective threw
// (EvaluationError) after stopping NLopt.
OptimizerSummary minimize(Evaluator& e, const OptimizerOptions& o);

}  // namespace luding::fit
