// The replay's start-phase average (`dem.phase average`) and the shapes the dt-aware fit reads
// (replay.hpp), over engine::replay. Apart from replay.cpp so that the step loop's translation
// unit (and GCC's inlining there) stays as it is: in one unit with these, push_back of the
// ledger's events left run<C> (+0.2 % instructions per collision, callgrind).
#include <utility>

#include "phase_runs.hpp"
#include "replay.hpp"

namespace luding::engine {

namespace {
PhaseRuns phase_runs(const dem::ReplaySetup& s, int phases) {
  return run_phases(s, phases, "dem replay", [&s](double gap) {
    dem::ReplaySetup sk = s;
    sk.start_gap = gap;
    return replay(sk);
  });
}

dem::ReplayResult replay_result_of(const model::CollisionResult& c) {
  dem::ReplayResult r;
  r.restitution = c.restitution;
  r.stuck = c.stuck;
  r.contact_time = c.contact_time;
  r.max_overlap = c.max_overlap;
  r.max_force = c.max_force;
  r.exit_velocity = c.exit_velocity;
  r.residual_overlap = c.residual_overlap;
  r.steps = c.solver.steps;
  return r;
}
}  // namespace

model::CollisionResult replay_phases_result(const dem::ReplaySetup& s, int phases) {
  PhaseRuns runs = phase_runs(s, phases);
  model::CollisionResult first = std::move(runs.first);
  first.restitution = runs.mean_e_n();
  first.exit_velocity = first.restitution * s.v0;  // consistent with the (phase-averaged) restitution
  first.phases = runs.spread;
  return first;
}

dem::ReplayResult replay_result(const dem::ReplaySetup& s) { return replay_result_of(replay(s)); }

// The replays of replay_phases_result, k = 0's as it ran.
dem::PhaseSummary replay_phases(const dem::ReplaySetup& s, int phases) {
  const PhaseRuns runs = phase_runs(s, phases);
  dem::PhaseSummary sum;
  sum.first = replay_result_of(runs.first);
  sum.min = runs.spread.min;
  sum.max = runs.spread.max;
  sum.stuck = runs.spread.stuck;
  sum.mean = runs.mean_e_n();
  return sum;
}

}  // namespace luding::engine
