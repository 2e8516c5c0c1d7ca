#pragma once
// Oblique two-body replays of the velocity-Verlet codes (LIGGGHTS, Aspherix, MercuryDPM) with
// rigid_body kinematics, as the codes move their particles (docs/dialects.md "Oblique replays"):
// planar motion in (x, z), spins about y, the normal along the line of centres, the code's
// tangential spring carried and limited as its source reads (tangential_liggghts.hpp,
// tangential_mercury.hpp). The normal force is the code's routine of the head-on replay.
#include "model/oblique.hpp"
#include "model/stiffness.hpp"
#include "replay.hpp"

namespace luding::dem {

// LIGGGHTS `tangential history` (tangential_model_history.h) or `tangential tan_luding`
// (tangential_model_luding_tn.h); MercuryDPM and Aspherix have one rule each.
enum class TangentialModel { history, tan_luding };

// LIGGGHTS `rolling_friction` (pair_style gran … rolling_friction NAME): none, epsd2
// (rolling_model_epsd2.h: a spring k1 R*² on the relative spin, limited by μ_r |F_n| R*), cdt
// (rolling_model_cdt.h: a constant torque μ_r k1 δ R* against the relative spin), luding
// (rolling_model_luding.h: a spring k1 k_R R*² limited by μ_r |F_n + kc δ − f0| R*, with a dashpot
// γt c_R 2 sqrt(I_r k_r) while it holds) or epsd (rolling_model_epsd.h: a spring 2.25 k1 μ_r² R*²
// limited by μ_r |F_n| R*, with a dashpot c_R 2 sqrt(I_r kr) while it holds).
enum class RollingModel { none, epsd2, cdt, luding, epsd };

// The codes replay_oblique_vv replays: the velocity-Verlet codes whose tangential model is read
// (not LIGGGHTS <= 3.0.4, whose 2.x-era tangential history is not).
constexpr bool has_oblique_vv(Code c) { return velocity_verlet(c) && c != Code::liggghts_hysteresis_304; }

// What a case says about the tangential contact, independent of k1 and γn (which a fit moves):
// the LIGGGHTS ratio properties of tan_luding and the switches.
struct ObliqueLaw {
  TangentialModel model = TangentialModel::history;
  double stiffness_ratio = 1.0;  // coeffFrictionStiffness: k_t/k1 (tan_luding)
  double viscosity_ratio = 1.0;  // FrictionViscosity: γ_t/γ_t(normal model) (tan_luding)
  double dynamic_ratio = 1.0;    // FluidViscosity: μ_d/μ_s (tan_luding; the name is LIGGGHTS')
  bool tangential_damping = true;  // γ_t = γn (on) or 0
  bool two_sevenths = false;       // MercuryDPM slidingStiffness = 2/7 k1 (conventions.tangential_stiffness)
  RollingModel rolling = RollingModel::none;  // dem.rolling_friction (LIGGGHTS)
  double mu_r = 0.0;                          // coefficientRollingFriction (Woo: statR)
  // Woo's rolling spring and viscosity (LudingMat krDivKn, viscR; dem.krDivKn, dem.viscR): 0
  // with μ_r = 0 (statR = 0 makes the rolling torque zero whatever they are, Luding.cpp:215).
  double kr_div_kn = 0.0;
  double visc_r = 0.0;       // [N m s]
  bool woo_rolling = false;  // μ_r is Woo's statR (dem.code woo); else the Woo export writes statR 0
  double roll_stiffness = 0.0;                // coeffRollingStiffness k_R (luding: kr = k1 k_R R*²)
  double roll_visc = 0.0;                     // coefficientRollingViscousDamping c_R (luding, epsd)
};

// The resolved tangential law of one replay.
struct TangentialLaw {
  TangentialModel model = TangentialModel::history;
  double mu = 0.0;       // μ_s, coefficientFriction
  double mu_d = 0.0;     // μ_d (= μ_s except tan_luding)
  double kt = 0.0;       // [N/m]
  double gamma_t = 0.0;  // [N s/m]
  RollingModel rolling = RollingModel::none;
  double mu_r = 0.0;  // coefficientRollingFriction
  double roll_stiffness = 0.0;  // coeffRollingStiffness (luding)
  double roll_visc = 0.0;       // coefficientRollingViscousDamping (luding, epsd)
  double gamma_roll = 0.0;      // sidata.gammat: γn or 0, before tan_luding's ratio (luding)
};

struct ObliqueSetup {
  ReplaySetup s;       // v0: the normal approach speed; start_gap along the first-contact normal
  double v_t = 0.0;    // tangential approach speed [m/s] (v0 tan θ)
  TangentialLaw tan;
};

// k_t, γt, μ_d of `law` for the code and the normal law p (k1, γn as the replay's).
inline TangentialLaw resolve_tangential(Code c, const ObliqueLaw& law, double mu, double k1, double gamma_n) {
  TangentialLaw t;
  t.model = law.model;
  t.mu = t.mu_d = mu;
  const double gt = law.tangential_damping ? gamma_n : 0.0;  // normal_model_luding.h:140-143
  t.kt = k1;                                                  // kt = kn (LIGGGHTS, Aspherix)
  t.gamma_t = gt;
  t.rolling = law.rolling;
  t.mu_r = law.mu_r;
  t.roll_stiffness = law.roll_stiffness;
  t.roll_visc = law.roll_visc;
  t.gamma_roll = gt;  // normal_model_luding.h:138-140,200; tan_luding scales a copy (:134)
  if (c == Code::mercurydpm && law.two_sevenths) t.kt = model::two_sevenths(k1);
  if (law.model == TangentialModel::tan_luding) {  // tangential_model_luding_tn.h:107-125
    t.kt = k1 * law.stiffness_ratio;
    t.gamma_t = gt * law.viscosity_ratio;
    t.mu_d = mu * law.dynamic_ratio;
  }
  return t;
}

}  // namespace luding::dem
