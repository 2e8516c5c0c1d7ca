#include "pairs_fit.hpp"

#include "fit/joint.hpp"
#include "io/budget.hpp"
#include "io/dem_fit.hpp"
#include "io/error.hpp"
#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"

namespace luding::io {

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
                                       const std::vector<fit::Param>& shared, const PairsFitHooks& h) {
  std::vector<fit::Problem> problems;
  std::size_t collisions = 0, others = 0;
  for (Target& t : ts) {
    if (h.prepare) h.prepare(t);
    problems.push_back(build_problem(t));
    collisions += t.restitution.size() + t.contact_time.size(), others += t.pull_off.size();
  }
  const fit::JointProblem jp = fit::joint_problem(problems, shared);
  fit::FitOptions fo = fit_options(ts.front().optimizer);
  const bool given = fo.optimizer.max_evaluations > 0;
  const long budget = given ? fo.optimizer.max_evaluations : fit::default_budget(jp.problem.free.size(), collisions, others);
  for (const Target& t : ts) budget::check_fit(t, budget, given);
  if (h.progress) fo.optimizer.progress = h.progress(budget);
  const fit::FitResult r = fit::fit(jp.problem, fo);
  const std::vector<fit::FitResult> parts = fit::split_result(jp, r);
  nlohmann::json values = nlohmann::json::object();
  for (std::size_t s = 0; s < shared.size(); ++s) values[fit::param_symbol(shared[s])] = r.values[s];
  std::vector<nlohmann::json> out;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    if (h.report) h.report(pairs[k], parts[k]);
    nlohmann::json j = fit_json(ts[k], parts[k], r.optimizer.max_evaluations, fo.optimizer.seed);
    add_dem_fit(ts[k], parts[k], j);
    j["shared"] = values;
    j["joint_objective"] = r.objective;
    out.push_back(std::move(j));
  }
  return out;
}
}  // namespace

nlohmann::json fit_pairs(const nlohmann::json& doc, const PairsFitHooks& h) {
  const std::vector<PairTarget> pairs = split_pairs(doc);
  const std::vector<fit::Param> shared = shared_parameters(doc);
  std::vector<PairBlock> blocks;
  std::vector<Target> targets;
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
    const std::vector<nlohmann::json> results = fit_shared(pairs, std::move(targets), shared, h);
    for (std::size_t k = 0; k < pairs.size(); ++k) blocks.push_back({pairs[k], results[k]});
  }
  nlohmann::json j = pairs_result(blocks);
  if (!shared.empty()) j["shared"] = blocks.front().result.at("shared");
  return j;
}

}  // namespace luding::io
