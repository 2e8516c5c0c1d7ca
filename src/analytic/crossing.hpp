#pragma once
// Level crossings on a monotone piece of the closed form (docs/exact-solver.md "Events", item
// 3), as values: the time, and the state there when the search already has it.
#include <cmath>

#include "model/switching.hpp"
#include "oscillator.hpp"

namespace luding::analytic::detail {

struct Crossing {
  double t = INFINITY;  // INFINITY: no crossing on the piece
  Phase at;             // the state at t, when `known`
  bool known = false;   // false: evaluate mo.at(t)
};

// The crossing ahead of a piece that starts short of the level (s0 = dir (x0 − level) < 0).
Crossing crossing_ahead(const Motion& mo, double level, int dir, double s0, double tau, const Phase& end, long& evals);

// Crossing of x = level in direction dir on the monotone piece [0, tau] of mo, which moves in
// direction `moving` (mo.direction(), once per piece); tau = INFINITY: a final piece; `end` =
// mo.at(tau) when tau is finite. A level the piece starts on (within rounding) only counts when
// the piece moves through it in its direction. `evals` counts the closed-form evaluations of the
// search (the solver's rhs_evaluations). Inline: most guards of a piece end here, without a call.
inline Crossing level_crossing(const Motion& mo, int moving, double level, int dir, double tau, const Phase& end,
                               long& evals) {
  if (moving != dir) return {};
  const double s0 = dir * (mo.x0() - level);
  if (s0 > model::level_tolerance(level, mo.x0())) return {};  // already beyond: no crossing ahead
  if (s0 >= 0.0) return {0.0, {}, false};
  return crossing_ahead(mo, level, dir, s0, tau, end, evals);
}

}  // namespace luding::analytic::detail
