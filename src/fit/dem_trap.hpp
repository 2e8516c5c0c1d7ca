#pragma once
// "Never separates" for the fit's replays (docs/fit.md "dt-aware fit", speed): a replay that has
// not separated after a few contact periods is tested for capture on its code's own un/reloading
// line; only a replay the test cannot decide runs on to the contract's 100 periods.
#include "dem/replay.hpp"

namespace luding::fit {

// True when the end state of `r` (a replay of `s` that did not separate) is provably captured:
// the code's routine is on one straight line (branch unloading, the history unchanged) over the
// whole reach of the orbit, and that reach, from the discrete oscillator's invariant
// (δ − δeq)² + δ'²/(ω² (1 − ω² dt²/4)) with a 1 % margin, stays inside the overlap's positive
// range. An undamped orbit keeps that invariant; a dashpot only shrinks it.
bool never_separates(const dem::ReplaySetup& s, const dem::ReplayResult& r);

// dem::replay with the early exit: stops after `short_periods` contact periods (on k1) when
// never_separates holds, else runs as dem::replay (the same result, the same steps to separation).
dem::ReplayResult replay_until_trapped(const dem::ReplaySetup& s, double short_periods = 5.0);

// dem::replay_phases with replay_until_trapped: the same summary (the same arithmetic).
dem::PhaseSummary replay_phases_until_trapped(const dem::ReplaySetup& s, int phases);

}  // namespace luding::fit
