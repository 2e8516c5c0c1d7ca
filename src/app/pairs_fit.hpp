#pragma once
// The fit of a TARGET with `pairs` (docs/fit.md "Several materials"), for the CLI and the Python
// module alike: each pair alone through the caller's single-pair fit, or, with `shared`, all pairs
// as one joint fit (fit/joint.hpp). Never prints: the caller's hooks report.
#include <functional>
#include <nlohmann/json.hpp>

#include "fit/fit.hpp"
#include "io/pairs.hpp"
#include "io/target.hpp"

namespace luding::app {

using io::PairTarget;
using io::Target;

struct PairsFitHooks {
  std::function<void(Target&)> prepare;              // the command's overrides (solver, optimizer, export checks)
  std::function<nlohmann::json(Target)> fit_one;     // one pair alone, prepared: its result document
  std::function<void(const PairTarget&)> started;    // optional: a pair begins (alone) or is read (shared)
  std::function<std::function<void(const fit::Progress&)>(long budget)> progress;  // optional (joint fit)
  std::function<void(const PairTarget&, const fit::FitResult&)> report;  // optional: each pair's part of the joint fit
};

// {"ludingcal", "pairs": [...], "shared"?}; InputError naming pairs[k]... / shared[k].
nlohmann::json fit_pairs(const nlohmann::json& target, const PairsFitHooks& hooks);

}  // namespace luding::app
