#pragma once
// `dem.phase average` (docs/dialects.md "Replay"): the one loop over the start offsets that every
// replay averages over — head-on (replay.cpp: replay_phases_result, replay_phases), Yade / Woo
// oblique (replay_oblique_leapfrog.cpp) and the velocity-Verlet codes oblique
// (replay_oblique_vv.cpp). Each caller forms its own means from the sums.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "dem/replay.hpp"
#include "model/collision.hpp"

namespace luding::engine {

// The replays at `phases` start offsets and their sums.
struct PhaseRuns {
  model::CollisionResult first;   // k = 0's (start_gap as given), as it ran
  model::PhaseSpread spread;      // count, stuck, min and max of e_n
  double e_n = 0.0;               // Σ e_n over every phase (a stuck one counts 0)
  double e_t = 0.0, angle = 0.0;  // Σ e_t and Σ rebound angle over the phases that separated
  int apart() const { return spread.count - spread.stuck; }
  double mean_e_n() const { return e_n / spread.count; }
};

// run(start_gap) → the CollisionResult of one replay, for start_gap = s.start_gap + (k/phases)
// v0 dt, k = 0 … phases − 1 (s: the normal setup, for start_gap, v0 and dt). `what` names the
// replay in the error for phases < 1 (std::invalid_argument).
template <class Run>
PhaseRuns run_phases(const dem::ReplaySetup& s, int phases, const char* what, Run&& run) {
  if (phases < 1) throw std::invalid_argument(std::string(what) + ": phases must be >= 1");
  PhaseRuns out;
  out.spread = {phases, 0, 0.0, 0.0};
  for (int k = 0; k < phases; ++k) {
    model::CollisionResult r = run(s.start_gap + (double(k) / phases) * s.v0 * s.dt);
    if (k == 0) out.spread.min = out.spread.max = r.restitution;
    out.spread.min = std::min(out.spread.min, r.restitution);
    out.spread.max = std::max(out.spread.max, r.restitution);
    out.spread.stuck += r.stuck ? 1 : 0;
    out.e_n += r.restitution;
    if (!r.stuck) out.e_t += r.restitution_tangential, out.angle += r.rebound_angle_deg;
    if (k == 0) out.first = std::move(r);
  }
  return out;
}

}  // namespace luding::engine
