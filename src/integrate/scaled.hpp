#pragma once
// Scaled variables (numerics.md) and the normal force of one branch in them.
// τ = t/T with T = √(m*/k1); x = δ/D with D = v0 T; v = δ'/v0 = dx/dτ; forces F/(k1 D);
// energies E/(m* v0²) (= E/(k1 D²)). In these units the loading line is x'' = −x.
#include "model/branch.hpp"
#include "model/collision.hpp"
#include "model/history.hpp"
#include "model/params.hpp"
#include "model/scaling.hpp"

namespace luding::integrate::detail {

// model/scaling.hpp, the exact solver's too; damping here in gamma_unit() (γ_scaled = γ T/m*).
using model::Scaling;

// Speed-dependent damping of eq. (11), local Stokes number (viscous on, stokes = local).
struct LocalDamping {
  const model::LawParams* p = nullptr;
  model::Pair pair;
  Scaling sc;
  double g(double v) const;  // scaled γ at scaled speed |v|
};

// Normal force on one branch (model/switching.hpp branch_force, eq. 7, 8), scaled:
// F = k x + c + g(v) v; f_hys = hk x + hc (clipped at 0 from below on the limitForce dent).
struct BranchForce {
  model::Branch branch = model::Branch::separated;
  double k = 0.0, c = 0.0;
  double g = 0.0;                       // constant damping (γ T/m*)
  const LocalDamping* local = nullptr;  // set: damping depends on |v| (eq. 11 local)
  bool contact = false;                 // δ > 0 here: f0, Coulomb force and tangential act
  double hk = 0.0, hc = 0.0;            // f_hys = hk x + hc (both 0 off contact)
  bool hclip = false;
  double f0 = 0.0, kc = 0.0;  // scaled f0 and kc/k1 (for F_C, eq. 12)

  double g_at(double v) const { return local ? local->g(v) : g; }
  double damping(double v) const { return g_at(v) * v; }
  double damping_slope(double v) const;  // d(g(v) v)/dv
  double force(double x, double v) const { return k * x + c + damping(v); }
  double hysteretic(double x) const {  // hk = hc = 0 off contact (make_branch_force)
    const double f = hk * x + hc;
    return (hclip && f < 0.0) ? 0.0 : f;
  }
  double conservative(double x) const;  // f0 in contact, eq. (8) outside (both conservative)
  // ∫ f_hys dx from xa to xb in closed form (f_hys is linear in x on a branch, clipped at 0 on
  // the limitForce dent), the trapezoid written as the exact solver's accounting writes it.
  double hysteretic_work(double xa, double xb) const {
    if (hclip && hk > 0.0) {  // f_hys = 0 below its zero −hc/hk: only the part above counts
      const double z = -hc / hk;
      xa = xa > z ? xa : z;
      xb = xb > z ? xb : z;
    }
    return (xb - xa) * (0.5 * hk * (xa + xb) + hc);
  }
  bool undamped() const { return !local && g == 0.0; }
  // Work against the conservative part k x + c of the branch force from xa to xb: an undamped
  // motion conserves ½ v² + this. As a trapezoid of the force, not a difference of potentials
  // (½ k x² + c x cancels to ε k x² on a stiff line far from x = 0: kp/k1 = 1e6 lost 1e-10 in e²).
  double potential_rise(double xa, double xb) const { return (xb - xa) * (0.5 * k * (xa + xb) + c); }
  double force_rate(double x, double v) const;  // dF/dτ along the motion
  // A = F_n + kc δ − f0 (the Coulomb normal force of eq. 12 is μ|A|) and dA/dτ, summed so that
  // A = γ δ' holds exactly on the adhesive branch and in the dent (k + kc = 0, c − f0 = 0).
  double coulomb_base(double x, double v) const { return (k + kc) * x + (c - f0) + damping(v); }
  double coulomb_base_rate(double x, double v) const { return (k + kc) * v - damping_slope(v) * force(x, v); }
};

// gamma_si: the damping of branches where it is constant (γ_n, or γ frozen at first touch).
BranchForce make_branch_force(const model::LawParams& p, const Scaling& sc, const model::History& h, model::Branch b,
                              double gamma_si, const LocalDamping* local);

// Whether γ depends on the instantaneous speed (viscous on, local Stokes number).
inline bool local_stokes(const model::LawParams& p) {
  return p.viscous.on && p.conv.stokes == model::StokesMode::local;
}

}  // namespace luding::integrate::detail
