#pragma once
// The rigid_body continuum engine (conventions.kinematics rigid_body, docs/oblique.md): planar
// motion of two spheres (relative coordinates: overlap δ, orbit angle φ, specific orbital angular
// momentum ℓ = d² φ', d = R_i + R_j − δ) or of a sphere on a wall (δ and the slip speed along the
// fixed wall), spins ω_i, ω_j about y, the normal following the line of centres. Normal law: the
// branch forces and the switching table of model/ (the same guards as the GSL event loop); the
// tangential spring ξ lives in the contact plane and turns with the normal (LIGGGHTS' rotation:
// project out the normal part, keep the length — in the plane this is a scalar along t = ŷ × n);
// Coulomb limit μ|F_n + kc δ − f0| and damping γ_t as docs/integrator.md §5. GSL steps, events
// located on the switching functions by bracketing on a one-step re-integration.
#include "collide.hpp"
#include "model/collision.hpp"
#include "model/params.hpp"
#include "model/switching.hpp"

namespace luding::integrate {

// Throws std::invalid_argument for a scene it cannot run (local Stokes number: γ varies with the
// speed, not supported here), std::runtime_error when GSL fails or the pair neither separates
// nor is proven captured (the energy bound of docs/oblique.md "Capture") within the time limit.
model::CollisionResult collide_rigid_body(const model::LawParams& p, const model::Scene& s, const GslOptions& o);

namespace detail::rigid {

// State components (scaled as model::Scaling: lengths D = v0 T, time T, masses m*).
enum Index { DEL, VEL, PHI, ELL, WI, WJ, XI, WC, WV, WF, kDim };
// PHI, ELL for two spheres; for a wall PHI is the distance slid and ELL the slip speed w = g·t.

enum class Mode { off, stick, slip };

// Everything the right-hand side reads: the geometry, the current branch force and the mode.
struct Model {
  bool wall = false;
  double S = 0.0;           // R_i + R_j (spheres)
  double Ri = 0.0, Rj = 0.0;  // radii (Rj = 0 for a wall)
  double Ii = 0.0, Ij = 0.0;  // inertias (Ij = inf for a wall)
  double kt = 0.0, gt = 0.0, mu = 0.0, kc = 0.0, f0 = 0.0;
  // Current branch: F_n = k δ + c + g δ', contact = tangential acts (δ > 0 branches).
  double k = 0.0, c = 0.0, g = 0.0;
  bool contact = false;
  Mode mode = Mode::off;
  int s = 0;  // sliding force direction (slip)
};

double normal_force(const Model& m, const double* y);
// A = F_n + kc δ − f0 (the Coulomb limit is μ|A|), summed so that it is exactly g δ' where k = −kc.
double coulomb_base(const Model& m, const double* y);
// Contact-point slip velocity u_s = u·t_φ (t_φ = dn/dφ): −ℓ/d − (R_i ω_i + R_j ω_j), wall w − R_i ω_i.
double slip_velocity(const Model& m, const double* y);
// Tangential force on body i along t_φ in the current mode.
double tangential_force(const Model& m, const double* y);
void rhs(const Model& m, const double* y, double* f);
// The centres' relative velocity g·t_φ.
double tangential_speed(const Model& m, const double* y);

// Tangential switching functions: in stick ±f_t − F_C (direction +1); in slip the persistence
// S = s ḟ_t^stick − Ḟ_C (−1) and A (its sign change re-decides).
enum class TSwitch { stick_plus, stick_minus, slip_end, coulomb_zero };
double tswitch_value(const Model& m, TSwitch k, const double* y);
// Mode after an event or at a contact start (may set ξ onto the cone); forbid: a slip direction
// that just ended.
void decide_mode(Model& m, double* y, int forbid = 0);

}  // namespace detail::rigid
}  // namespace luding::integrate
