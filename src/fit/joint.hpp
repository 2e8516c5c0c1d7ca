#pragma once
// Several pairs fitted as one (issue 20, docs/fit.md "Several materials"): the `shared` parameters
// take one value across all pairs, the others stay each pair's own. One parameter vector, one law
// per pair (Problem::joint), the pairs' χ² summed, searched, bounded and profiled by fit() as any
// single fit; the result is then split back into one FitResult per pair.
#include <memory>
#include <string>
#include <vector>

#include "fit/fit.hpp"

namespace luding::fit {

// One shared parameter: one value for the listed pairs (indices into the pairs; empty: all pairs).
struct SharedParameter {
  Param param = Param::k1;
  std::vector<std::size_t> pairs;
  bool applies(std::size_t k) const;
};

struct JointProblem {
  Problem problem;                                 // give it to fit()
  std::vector<Problem> pairs;                      // each pair's problem, bounds resolved
  std::vector<std::vector<std::size_t>> coords;    // pair k's parameters: their joint coordinates
  std::vector<std::vector<Param>> params;          // ... and which parameter each is
  std::vector<SharedParameter> shared;              // coordinate s is shared[s]
  std::vector<std::vector<std::string>> notes;     // per pair: a shared value it takes without freeing it
  std::shared_ptr<const LawMap> map;
};

// pairs: each pair's problem as a single fit would have it. A shared parameter takes the bounds
// common to its pairs that free it (their intersection) and applies to all its pairs. Throws
// std::invalid_argument naming `shared[s]` for a parameter none of its pairs frees, with disjoint
// bounds, or shared twice by one pair. `names` (one per pair; missing: "pair k", 1-based) name
// the parameters in the joint fit's warnings (Problem::names): a pair's own `k1 of pair "A-wall"`,
// one shared by some pairs only `phi_f shared by "A-A", "A-wall"`, one shared by all its symbol.
// Each pair's bound on replay work (bound_replay_work) applies to the coordinates it takes.
JointProblem joint_problem(const std::vector<Problem>& pairs, const std::vector<SharedParameter>& shared,
                           const std::vector<std::string>& names = {});

// Pair k's result: its parameters (the shared ones included), values, bounds, law, residuals, own
// χ², and the joint fit's uncertainty and intervals restricted to them; the joint optimizer
// summary, convergence and warnings.
std::vector<FitResult> split_result(const JointProblem& j, const FitResult& joint);

}  // namespace luding::fit
