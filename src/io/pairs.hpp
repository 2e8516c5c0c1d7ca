#pragma once
// Several materials (issue 20 item 2, docs/fit.md "Several materials"): a TARGET with `pairs`, each
// a pair of atom types with its own case, free parameters and data. A layer above the single-pair
// fit: each pair is fitted by it, alone, or, with `shared` (one value across pairs), all pairs as
// one fit (fit/joint.hpp). The result holds one block per pair; the export writes N × N matrices.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fit/joint.hpp"

namespace luding::io {

bool has_pairs(const nlohmann::json& target);

struct PairTarget {
  std::size_t index = 0;  // position in `pairs`
  std::string name;
  int i = 1, j = 1;           // `types` (1-based); j is the wall's type when body 2 is a wall
  nlohmann::json target;      // the single-pair TARGET: {description, case, free, targets, optimizer}
};
// Validates `pairs` (InputError naming pairs[k].key): names unique, types [i, j] >= 1 and each
// unordered pair once, one radius/density/wall per type across pairs.
std::vector<PairTarget> split_pairs(const nlohmann::json& target);
// `shared`: each entry a fittable symbol (one value for all pairs) or {"symbol", "pairs": [names]}
// (one value for those pairs); no pair shares a symbol twice. InputError("shared[k]…") naming the
// value; empty if absent.
std::vector<fit::SharedParameter> shared_parameters(const nlohmann::json& target, const std::vector<PairTarget>& pairs);

struct PairBlock {
  PairTarget pair;
  nlohmann::json result;  // the single-pair fit result
};
// {"ludingcal": {version, command: "fit"}, "pairs": [{"name", "types", ...the pair's result}]}.
nlohmann::json pairs_result(const std::vector<PairBlock>& blocks);

bool is_pairs_result(const nlohmann::json& document);
// The export of every pair of a `pairs` result (dem/exports_multi.hpp); InputError("pairs") naming
// a pair of types without data, and the dt rule of export_step for each pair. When the step or
// the code is not the one a pair was fitted with, the replayed shift in e of each such pair is
// written as comment lines at the end (as export_at) and given in `shift` (for stderr).
std::string export_pairs(const nlohmann::json& result, const std::string& target, std::optional<double> dt,
                         std::vector<std::string>* shift = nullptr);

}  // namespace luding::io
