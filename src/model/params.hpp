#pragma once
// Parameters of the Luding normal contact law (docs/model.md §2), in symbols.
// Pure data: validated once at the edge (io/), never modified by the law.

namespace luding::model {

// docs/model.md "A1": what happens to the overlap beyond the plastic limit δ*.
enum class AbovePlasticLimit { kp_line, k1_unbounded };
// docs/model.md "A2": how δmax is lowered on the adhesive branch.
enum class AdhesiveReset { consistent, fixed_k2, none };
// docs/model.md eq. (11): where the Stokes number is evaluated.
enum class StokesMode { local, impact };

struct Conventions {
  AbovePlasticLimit above_plastic_limit = AbovePlasticLimit::kp_line;
  AdhesiveReset adhesive_reset = AdhesiveReset::consistent;
  bool limit_force = false;  // LIGGGHTS limitForce: clip F_n < 0 when kc = 0 and f0 = 0
  StokesMode stokes = StokesMode::local;
};

// Legendre et al. (2005) restitution law, eq. (11); only used when `on`.
struct Viscous {
  bool on = false;
  double fluid_viscosity = 0.0;  // μf [Pa s]
  double critical_stokes = 0.0;  // St_c [-]
  double max_restitution = 1.0;  // e_max [-]
};

// The tangential law of eq. (12) relative to the normal one: Coulomb μ, k_t/k1 and γ_t/γ_n (io/
// fills it from the case: coefficientFriction, coeffFrictionStiffness or conventions.tangential_stiffness,
// FrictionViscosity or tangential_damping). Engines read the absolute model::Tangential of the scene;
// the friction fit (fit/friction.hpp) rebuilds that from these ratios at the fitted k1 and γ_n.
struct TangentialLaw {
  double mu = 0.0;
  double kt_ratio = 1.0;  // k_t/k1
  double gt_ratio = 1.0;  // γ_t/γ_n
};

// Everything the force law needs. a12 = 2R*, delta_c = range of the non-contact force (0 = off).
struct LawParams {
  double k1 = 0.0;       // loading stiffness [N/m]
  double kp = 0.0;       // maximal un/reloading stiffness [N/m], kp > k1
  double kc = 0.0;       // adhesion stiffness [N/m], >= 0
  double phi_f = 0.0;    // plasticity depth [-], > 0
  double f0 = 0.0;       // constant pull-off force [N], <= 0
  double a12 = 0.0;      // reduced radius 2R* [m]
  double delta_c = 0.0;  // non-contact range (cdf − 1)(R_i + R_j) [m], eq. (8)
  double gamma_n = 0.0;  // normal viscous damping [N s/m], eq. (10)
  Viscous viscous;
  Conventions conv;
  TangentialLaw tangential;  // oblique impacts only
};

// Inertia and geometry of the pair (docs/model.md §1).
struct Pair {
  double m_eff = 0.0;  // m* [kg]
  double r_eff = 0.0;  // R* [m]
};

// eq. (2): δ* = kp/(kp − k1) φf a12.
inline double delta_star(const LawParams& p) { return p.kp / (p.kp - p.k1) * p.phi_f * p.a12; }

// True when no attractive force exists anywhere (kc = 0 and f0 = 0): adhesion checks can be skipped.
inline bool cohesionless(const LawParams& p) { return p.kc == 0.0 && p.f0 == 0.0; }

}  // namespace luding::model
