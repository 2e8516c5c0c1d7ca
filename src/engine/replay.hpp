#pragma once
// The engine method `dem:<code>` (docs/dialects.md "Replay"): a DEM code's fixed-step replay
// (dem/runner.hpp) closed by the house ledger (model/ledger.hpp) into the CollisionResult every
// engine returns — events, maxima, the residual overlap, the energy balance and the capture.
//
// Capture is decided from the motion, never by a time-out (as analytic/capture.cpp): a pair
// that turns back inwards inside the interaction range after separating has not the energy to
// leave (no branch of the law gives energy back), and a pair coasting through the force-free
// dent is stopped by the dashpot where the scheme's geometric decay says. The codes with Singh's
// fixed-k2 reset are the exception (their loop can give energy back, engine/replay_loop.hpp
// Run0::singh): a turn counts only off the reset, and a pair still chattering through it after
// ReplaySetup::max_periods contact periods is stuck. For the other codes that limit is an error.
#include "collide.hpp"
#include "dem/replay.hpp"
#include "model/collision.hpp"

namespace luding::engine {

// One replay at s.start_gap (s.law complete, s.dt set). Energies [J]: impact, rebound, the
// scheme's work — plastic = the trapezoidal ∫ f_hys dδ over the routine calls, viscous = the
// same of the rest of the force (dashpot, limitForce's clip) less the potential of f0 — and
// what a captured pair keeps (left). What the scheme does not balance is
// dem_unbalanced_energy(r). Throws std::invalid_argument (setup), std::runtime_error (limit).
model::CollisionResult replay(const dem::ReplaySetup& s);

// `phases` start offsets (k/phases) v0 dt, k = 0 … phases − 1, added to start_gap: the result
// of k = 0 with the mean restitution, exit_velocity = mean × v0 and CollisionResult::phases.
model::CollisionResult replay_phases_result(const dem::ReplaySetup& s, int phases);

// The method dem:<code> of engine::collide: the replay of c.setup with the law p (dem::with_law),
// v0 = s.approach_speed and dt = model::fixed_step(c.dt, c.steps_per_period, m*, kp).
model::CollisionResult collide_dem(const model::LawParams& p, const model::Scene& s, const DemConfig& c);
dem::ReplaySetup dem_setup(const model::LawParams& p, const model::Scene& s, const DemConfig& c);

// impact − (rebound + plastic + viscous + friction + left) [J]: the fixed-step scheme's energy
// error (round-off and the step across f0's switch at δ = 0 for an exit).
double dem_unbalanced_energy(const model::CollisionResult& r);

// The same replays in the shapes the dt-aware fit reads (dem/replay.hpp).
dem::ReplayResult replay_result(const dem::ReplaySetup& s);
dem::PhaseSummary replay_phases(const dem::ReplaySetup& s, int phases);

}  // namespace luding::engine
