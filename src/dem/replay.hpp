#pragma once
// Fixed-step two-body replay of a DEM code (docs/dialects.md "Replay"): its setup, exactly n
// steps (replay_steps, for comparisons with real runs) and the shapes of its results. The step
// itself is dem/runner.hpp; a replay until exit or capture is the engine's method `dem:<code>`
// (engine/replay.hpp), which closes the house ledger (model/ledger.hpp) like every engine.
#include "dialect.hpp"

namespace luding::dem {

struct ReplaySetup {
  Params law;
  double m1 = 0.0, m2 = 0.0;   // [kg]; m2 = 0: body 2 is a fixed wall
  double r1 = 0.0, r2 = 0.0;   // radii [m] (r2 unused for a wall)
  double v0 = 0.0;             // relative normal approach speed [m/s], > 0
  double start_gap = 0.0;      // surface gap at t = 0 [m]
  double dt = 0.0;             // [s]
  double x1 = 0.0;             // position of body 1 at t = 0 (body 2 follows from the gap)
  // Neither separated nor captured this many t_c = π √(m*/k1) after the first contact: an
  // error (std::runtime_error), not a capture — capture is decided by the ledger's rule.
  double max_periods = 100;
};

// Positions and *reported* velocities (full-step for VV, mid-step for leapfrog) of both bodies.
struct Kinematics {
  double x1 = 0.0, x2 = 0.0, v1 = 0.0, v2 = 0.0;
  double force = 0.0;  // last normal force, repulsive positive
  State state;
};

// One replay as the fit's forward model reads it (engine::replay_result, from the engine's
// CollisionResult).
struct ReplayResult {
  double restitution = 0.0;  // separation speed / v0 (0 when stuck)
  bool stuck = false;
  double contact_time = 0.0;  // steps with an active contact × dt [s]
  double max_overlap = 0.0, max_force = 0.0;
  double exit_velocity = 0.0;  // relative separation speed [m/s]
  // δ0 of the code's un/reloading line (plastic_overlap) for the history the code holds after
  // the last compression step (the last routine call at a larger overlap than the call before):
  // the dent of the last compression peak, as collide's residual_overlap; a later adhesive
  // reset of δmax (which moves the line to the separating bodies) is not counted.
  double residual_overlap = 0.0;
  long steps = 0;
};

double effective_mass(const ReplaySetup& s);

// t_c = π √(m*/k) (the contact period on stiffness k).
double contact_period(const ReplaySetup& s, double k);

// Exactly n steps (what a code prints after `run n`), for comparisons with real runs.
Kinematics replay_steps(const ReplaySetup& s, long n);

// Throws std::invalid_argument for a setup that cannot run (or would need more than 1e9 steps).
void check_setup(const ReplaySetup& s);

// `phase: average`: start offsets (k/phases) v0 dt, k = 0 … phases − 1, added to start_gap
// (engine::replay_phases).
struct PhaseSummary {
  double mean = 0.0, min = 0.0, max = 0.0;
  ReplayResult first;  // the k = 0 replay (start_gap as given)
  int stuck = 0;       // phases that stuck
};

}  // namespace luding::dem
