#pragma once
// Warnings of a fit (docs/fit.md "Warnings"): unreachable data, non-identifiable combinations
// (named, with the data that would resolve them), strong correlations, parameters on a bound,
// poor fits, local minima from different starts that disagree, budget exhausted.
#include <string>
#include <vector>

#include "fit/optimizer.hpp"
#include "fit/problem.hpp"
#include "fit/uncertainty.hpp"

namespace luding::fit {

// Before fitting: data farther than 3σ outside Residual::attainable().
std::vector<std::string> reachability_warnings(const Problem& p);

// "kp/k1, kc/k1, phi_f*sqrt(k1)": the combinations a degeneracy leaves determined; `names` (where
// given and not empty) replace the symbols (Problem::names).
std::string determined_combinations(const Degeneracy& d, const std::vector<Param>& params,
                                    const std::vector<double>& x, const std::vector<std::string>& names = {});

// After fitting, at the best point u.
std::vector<std::string> fit_warnings(const Evaluator& e, const std::vector<double>& u, const OptimizerSummary& s,
                                      const Uncertainty& unc, long max_evaluations);

}  // namespace luding::fit
