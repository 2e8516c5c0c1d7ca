#pragma once
// Oblique DEM replays with rigid_body kinematics (what the codes do), docs/dialects.md "Oblique
// replays": the leapfrog codes here (Yade, Woo: replay_oblique_leapfrog.cpp).
#include "dem/oblique.hpp"
#include "dem/oblique_leapfrog.hpp"
#include "model/collision.hpp"

namespace luding::engine {

// Whether replay_oblique_leapfrog runs this code.
bool oblique_leapfrog_code(dem::Code c);

// One oblique replay of Yade or Woo from the setup to separation. restitution,
// restitution_tangential and rebound_angle_deg in the frame of the first contact normal
// (model::frame_outcome), `separation` in the frame at separation, normal_turn_deg, both spins;
// contact_time, max_overlap, max_force (normal). Energies: impact and rebound are the pair's
// kinetic energy (translation and spin, the leapfrog's mid-step velocities) before and after;
// plastic = −Σ f_hys n·Δ, viscous = the rest of the normal force's work, friction = the
// tangential force's and the torques' (Δ = the kick's (v_{n−½} + v_{n+½}) dt/2, which makes the
// balance exact to round-off); a stuck pair's left is its kinetic energy, its springs' stored
// energy staying inside plastic and friction.
// A pair still in contact max_periods contact periods (on k1) after the first contact is stuck
// (restitution 0, the oblique fields NaN). Throws std::invalid_argument for a setup that cannot
// run (dem::check_oblique).
model::CollisionResult replay_oblique_leapfrog(const dem::LeapfrogSetup& o);

// `dem.phase` average for an oblique replay: `phases` start offsets (k/phases) v0 dt added to
// start_gap, as engine::replay_phases_result. The result of k = 0 with the mean e_n (stuck
// phases count 0, as head-on), the mean e_t of the phases that separated, exit_velocity =
// mean e_n × v0, and CollisionResult::phases (the spread of e_n); the other fields are k = 0's.
model::CollisionResult replay_oblique_phases(const dem::LeapfrogSetup& o, int phases);

// The oblique setup of a scene: the normal replay r (engine::dem_setup), the scene's angle and
// tangential spring (Scene::tangential: μ = tanφ, k_t, γ_t = Woo's viscT; Yade shears with G0 =
// γn), inertias from Scene::body_i/j when given, else 2/5 m r² (a solid sphere). Woo's rolling
// from `law` (Cp2_LudingMat_LudingPhys, Luding.cpp:35,40,43): statR = μ_r, kr = kp krDivKn a12
// (k2hat = kp, as the Woo export makes it), viscR; Yade has none (law.mu_r is refused for it).
dem::LeapfrogSetup leapfrog_setup(const dem::ReplaySetup& r, const model::Scene& s, const dem::ObliqueLaw& law = {});

// Exactly n steps of the code's oblique step from the setup (for comparisons with real runs):
// the planar state after them (mid-step velocities).
dem::Planar oblique_steps(const dem::LeapfrogSetup& o, long n);

}  // namespace luding::engine
