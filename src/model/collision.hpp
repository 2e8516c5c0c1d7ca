#pragma once
// Inputs and results of a two-body collision, shared by every engine (analytic/, integrate/).
// Pure data. <vector> is the one library header model/ uses besides <cmath>: the event list of
// a chattering contact has no fixed bound (docs/architecture.md).
#include <cmath>
#include <vector>

#include "branch.hpp"
#include "event.hpp"
#include "oblique.hpp"
#include "params.hpp"

namespace luding::model {

// Oblique impacts, eq. (12). Contact-point tangential mass m_t = 1/(1/m* + Σ R_i²/I_i).
struct Tangential {
  double mu = 0.0;       // Coulomb friction coefficient
  double k_t = 0.0;      // tangential spring stiffness (k1 or 2/7 k1)
  double gamma_t = 0.0;  // tangential damping (γ_n with tangential_damping on, else 0)
  double m_t = 0.0;      // effective tangential mass at the contact point [kg]
  double lever_i = 0.0;  // R_i / I_i: spin-up of body i per unit tangential impulse [1/(kg m)]
  double lever_j = 0.0;  // R_j / I_j (0 for a wall)
};

// One body of the pair for rigid_body kinematics (model/oblique.hpp); a wall has infinite mass,
// radius and inertia and never moves.
struct RigidBody {
  double mass = INFINITY, radius = INFINITY, inertia = INFINITY;
  bool wall() const { return std::isinf(mass); }
};

struct Scene {
  Pair pair;
  Kinematics kinematics = Kinematics::fixed_normal;
  RigidBody body_i, body_j;  // filled for every case; read by rigid_body engines only
  double approach_speed = 0.0;  // v0 > 0: relative normal approach speed far from contact [m/s]
  double angle_deg = 0.0;       // impact angle from the normal; 0 = head-on
  Tangential tangential;
  bool head_on() const { return angle_deg == 0.0; }
  double normal_speed() const { return approach_speed; }
  double tangential_speed() const { return approach_speed * std::tan(angle_deg * M_PI / 180.0); }
};

struct Event {
  double t = 0.0;
  EventKind kind = EventKind::branch_change;
  Branch branch = Branch::separated;  // branch the motion continues on after the event
  double overlap = 0.0;
  double force = 0.0;  // total normal force F_n at the event
};

// impact = rebound + plastic + viscous + friction + left, where `left` is the mechanical energy a
// captured pair keeps (kinetic + elastic on its line; 0 when the pair separates).
struct Energy {
  double impact = 0.0, rebound = 0.0, plastic = 0.0, viscous = 0.0, friction = 0.0, left = 0.0;
};

struct SolverStats {
  const char* method = "";
  long steps = 0;
  long rhs_evaluations = 0;
  long events = 0;
};

struct Sample {
  double t, overlap, rate, force;
  Branch branch;
};

// The tangential part of a trajectory sample of an oblique impact (eq. 12): the spring
// elongation ξ (on the Coulomb cone while sliding, 0 out of contact), the contact-point velocity
// u and the tangential force F_t. Head-on runs have none.
struct TangentialSample {
  double displacement, velocity, force;
};

// A fixed-step DEM replay averaged over start phases (engine method `dem:<code>`, `dem.phase`
// "average", docs/dialects.md): the number of phases, how many of them stuck, and the range of
// their restitution; count = 0 for every other engine.
struct PhaseSpread {
  int count = 0, stuck = 0;
  double min = NAN, max = NAN;
};

struct CollisionResult {
  double restitution = 0.0;  // |v_n out| / |v_n in|, 0 when stuck
  bool stuck = false;
  double contact_time = NAN;  // time with δ > 0 (NaN = null when stuck)
  double max_overlap = 0.0;
  double max_force = 0.0;
  double residual_overlap = 0.0;              // δ0 of the line after the last compression peak
  double exit_velocity = 0.0;                 // relative normal speed after leaving the range, 0 when stuck
  double restitution_tangential = NAN;        // −u_out/u_in at the contact point (NaN: head-on)
  double spin_out_i = NAN, spin_out_j = NAN;  // rebound angular velocities [rad/s]
  // Oblique runs: the centres' rebound angle in the first-contact frame (model::frame_outcome),
  // and e_n, e_t, rebound angle in the frame of the normal at separation, with the angle the
  // normal turned through (0 for fixed_normal). NaN head-on and when stuck.
  double rebound_angle_deg = NAN;
  FrameOutcome separation;
  double normal_turn_deg = NAN;
  // Capture: an undamped orbit [orbit_low, orbit_high] on a k2 line, or rest at rest_overlap.
  bool orbit = false;
  double orbit_low = NAN, orbit_high = NAN, rest_overlap = NAN;
  std::vector<Event> events;
  Energy energy;
  PhaseSpread phases;  // DEM replays only
  SolverStats solver;
  std::vector<Sample> trajectory;  // filled only when asked for (plots)
  // Oblique runs only: one per trajectory sample (empty head-on, so a head-on run pays nothing).
  std::vector<TangentialSample> tangential_trajectory;
};

}  // namespace luding::model
