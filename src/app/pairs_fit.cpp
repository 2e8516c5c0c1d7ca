#include "app/pairs_fit.hpp"

#include <algorithm>

#include "fit/joint.hpp"
#include "io/budget.hpp"
#include "io/dem_fit.hpp"
#include "io/error.hpp"
#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"

namespace luding::app {

using namespace io;

namespace {
Target parse_pair(const PairTarget& p) {
  try {
    return parse_target(p.target);
  } catch (const InputError& e) {
    throw InputError("pairs[" + std::to_string(p.index) + "]." + e.path(), e.message());
  }
}

// All pairs as one fit: the optimizer settings are the first pair's; the work budget is checked
// for every pair with the joint budget (its evaluations run every pair's data).
std::vector<nlohmann::json> fit_shared(const std::vector<PairTarget>& pairs, std::vector<Target> ts,
                                       const std::vector<fit::SharedParameter>& shared, const PairsFitHooks& h,
                                       nlohmann::json& all_shared) {
  std::vector<fit::Problem> problems;
  std::size_t collisions = 0, others = 0;
  for (Target& t : ts) {
    if (h.prepare) h.prepare(t);
    problems.push_back(build_problem(t));
    collisions += t.restitution.size() + t.contact_time.size(), others += t.pull_off.size();
  }
  std::vector<std::string> names;  // the joint fit's warnings say which pair's parameter
  for (const PairTarget& p : pairs) names.push_back(p.name);
  const fit::JointProblem jp = fit::joint_problem(problems, shared, names);
  fit::FitOptions fo = fit_options(ts.front().optimizer);
  const bool given = fo.optimizer.max_evaluations > 0;
  const long budget = given ? fo.optimizer.max_evaluations : fit::default_budget(jp.problem.free.size(), collisions, others);
  for (const Target& t : ts) budget::check_fit(t, budget, given);
  if (h.progress) fo.optimizer.progress = h.progress(budget);
  const fit::FitResult r = fit::fit(jp.problem, fo);
  const std::vector<fit::FitResult> parts = fit::split_result(jp, r);
  // [{symbol, pairs, value}]: every shared value once; each block lists those of its pair.
  std::vector<nlohmann::json> values;
  for (std::size_t s = 0; s < shared.size(); ++s) {
    nlohmann::json names = nlohmann::json::array();
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if (shared[s].applies(k)) names.push_back(pairs[k].name);
    values.push_back({{"symbol", fit::param_symbol(shared[s].param)}, {"pairs", names}, {"value", r.values[s]}});
  }
  all_shared = values;
  std::vector<nlohmann::json> out;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (h.report) h.report(pairs[k], parts[k]);
    nlohmann::json j = fit_json(ts[k], parts[k], r.optimizer.max_evaluations, fo.optimizer.seed);
    add_dem_fit(ts[k], parts[k], j);
    j["shared"] = nlohmann::json::array();
    for (std::size_t s = 0; s < shared.size(); ++s)
      if (shared[s].applies(k)) j["shared"].push_back(values[s]);
    j["joint_objective"] = r.objective;
    out.push_back(std::move(j));
  }
  return out;
}
}  // namespace

nlohmann::json fit_pairs(const nlohmann::json& doc, const PairsFitHooks& h) {
  const std::vector<PairTarget> pairs = split_pairs(doc);
  const std::vector<fit::SharedParameter> shared = shared_parameters(doc, pairs);
  std::vector<PairBlock> blocks;
  std::vector<Target> targets;
  nlohmann::json all_shared;
  for (const PairTarget& p : pairs) {
    if (h.started) h.started(p);
    Target t = parse_pair(p);
    if (!shared.empty()) {
      targets.push_back(std::move(t));
      continue;
    }
    if (h.prepare) h.prepare(t);
    blocks.push_back({p, h.fit_one(std::move(t))});
  }
  if (!shared.empty()) {
    const std::vector<nlohmann::json> results = fit_shared(pairs, std::move(targets), shared, h, all_shared);
    for (std::size_t k = 0; k < pairs.size(); ++k) blocks.push_back({pairs[k], results[k]});
  }
  nlohmann::json j = pairs_result(blocks);
  if (!shared.empty()) j["shared"] = all_shared;  // every shared value once
  return j;
}

}  // namespace luding::app
