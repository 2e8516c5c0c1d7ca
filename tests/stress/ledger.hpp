#pragma once
// The energy-ledger invariant (issue 12, item 4): impact = rebound + plastic + viscous + friction
// + left, for every engine. The residual is measured against the impact energy and against the
// largest account: in an f0 / kc well the plastic work and the (negative) energy left are κ times
// the impact energy and cancel, so no engine can close the ledger better than ε κ of the impact
// energy; the invariant is 1e-9 of the larger of the two (docs/benchmarks.md "Hardening").
#include <algorithm>
#include <cmath>

#include "model/collision.hpp"

namespace stress {

struct Ledger {
  double residual = 0.0;  // |impact − Σ sinks|
  double scale = 0.0;     // the largest account (≥ impact)
  double relative() const { return residual / scale; }
};

inline Ledger ledger(const luding::model::Energy& e) {
  const double sinks = e.rebound + e.plastic + e.viscous + e.friction + e.left;
  const double scale = std::max({e.impact, std::fabs(e.rebound), std::fabs(e.plastic), std::fabs(e.viscous),
                                 std::fabs(e.friction), std::fabs(e.left)});
  return {std::fabs(e.impact - sinks), scale};
}

}  // namespace stress
