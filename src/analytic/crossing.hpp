#pragma once
// Level crossings on a monotone piece of the closed form (docs/exact-solver.md "Events", item
// 3), as values: the time, and the state there when the search already has it.
#include <cmath>

#include "oscillator.hpp"

namespace luding::analytic::detail {

struct Crossing {
  double t = INFINITY;  // INFINITY: no crossing on the piece
  Phase at;             // the state at t, when `known`
  bool known = false;   // false: evaluate mo.at(t)
  long evals = 0;       // closed-form evaluations the search spent
};

// Crossing of x = level in direction dir on the monotone piece [0, tau] of mo (tau = INFINITY:
// a final piece); `end` = mo.at(tau) when tau is finite. A level the piece starts on (within
// rounding) only counts when the piece moves through it in its direction.
Crossing level_crossing(const Motion& mo, double level, int dir, double tau, const Phase& end);

}  // namespace luding::analytic::detail
