#pragma once
// Fixed-step two-body replay of a DEM code (docs/dialects.md "Replay"): the code's force routine
// (dialect.hpp) inside its integrator — velocity Verlet (LIGGGHTS, Aspherix, MercuryDPM) or
// leapfrog (Yade, Woo) — with its dashpot velocity, its reported velocity and its t = 0 rule.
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
  double stuck_periods = 100;  // not separated after this many t_c = π √(m*/k1): stuck
};

// Positions and *reported* velocities (full-step for VV, mid-step for leapfrog) of both bodies.
struct Kinematics {
  double x1 = 0.0, x2 = 0.0, v1 = 0.0, v2 = 0.0;
  double force = 0.0;  // last normal force, repulsive positive
  State state;
};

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
  Kinematics end;
};

double effective_mass(const ReplaySetup& s);

// t_c = π √(m*/k) (the contact period on stiffness k).
double contact_period(const ReplaySetup& s, double k);

// Exactly n steps (what a code prints after `run n`), for comparisons with real runs.
Kinematics replay_steps(const ReplaySetup& s, long n);

// Until separation (or `stuck`). Throws std::invalid_argument for a setup that cannot run.
ReplayResult replay(const ReplaySetup& s);

// `phase: average`: start offsets (k/phases) v0 dt, k = 0 … phases − 1, added to start_gap.
struct PhaseSummary {
  double mean = 0.0, min = 0.0, max = 0.0;
  ReplayResult first;  // the k = 0 replay (start_gap as given)
  int stuck = 0;       // phases that stuck
};
PhaseSummary replay_phases(const ReplaySetup& s, int phases);

}  // namespace luding::dem
