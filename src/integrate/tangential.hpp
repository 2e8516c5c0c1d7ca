#pragma once
// Tangential contact of oblique impacts, eq. (12), in scaled variables (docs/integrator.md):
// spring ξ (k_t), damping γ_t, Coulomb limit |F_t| ≤ F_C = μ |F_n + kc δ − f0| on the TOTAL
// tangential force, contact-point velocity u with effective mass m_t. Continuous-time limit of
// the LIGGGHTS rule (F_t ← F_C F_t/|F_t|, ξ = −(F_t + γ_t u)/k_t): two modes,
//   stick: ξ' = u,  F_t = −k_t ξ − γ_t u            while |F_t| ≤ F_C;
//   slip:  ξ slaved to the cone, F_t = s F_C (s = ±1) while the stick force would leave the cone.
#include "scaled.hpp"

namespace luding::integrate::detail {

struct TangentialModel {
  double kt = 0.0;  // k_t/k1
  double gt = 0.0;  // γ_t T/m*
  double r = 1.0;   // m*/m_t: u'' scale (u in units of v0)
  double mu = 0.0;  // Coulomb coefficient; +inf: no limit (the sticking limit)
};
TangentialModel make_tangential(const model::Scene& s, const Scaling& sc);

enum class TMode { off, stick, slip };
struct TState {
  TMode mode = TMode::off;
  int s = 0;       // direction of the sliding force (slip)
  int a_side = 0;  // sign of A = F_n + kc δ − f0 on this slip phase (its zero is a switch)
};

// F_C (scaled) and its rate; +inf when μ = ∞.
double coulomb_limit(const TangentialModel& tm, const BranchForce& bf, double x, double v);
double coulomb_rate(const TangentialModel& tm, const BranchForce& bf, double x, double v);
// Tangential force (scaled) in the current mode; ξ is only read while sticking.
double tangential_force(const TangentialModel& tm, const TState& ts, const BranchForce& bf, double x, double v,
                        double u, double xi);
// Slip persists while S = −s k_t u − γ_t F_C/m_t − dF_C/dt > 0 (the stick force would grow out
// of the cone faster than the cone grows), scaled.
double slip_persistence(const TangentialModel& tm, const BranchForce& bf, int s, double x, double v, double u);
// ξ on the cone while sliding: −(s F_C + γ_t u)/k_t.
double slaved_spring(const TangentialModel& tm, const BranchForce& bf, int s, double x, double v, double u);

// Mode after an event of the normal motion or a tangential switch (F_C and S jump at branch
// changes); may put ξ on the cone when sliding ends. y = the full scaled state. `forbid`: a slip
// direction not to re-enter (the one that just ended), 0 for none.
TState decide_mode(const TangentialModel& tm, const BranchForce& bf, TState ts, double* y, int forbid = 0);

// Switching functions of the tangential mode: a stick guard fires when ±F_t − F_C ↑ 0, the
// slip guard when S ↓ 0, the Coulomb-zero guard when A = F_n + kc δ − f0 changes sign.
enum class TSwitch { stick_plus, stick_minus, slip_end, coulomb_zero };
struct TGuard {
  TSwitch kind;
  int direction;
};
double tangential_switch_value(const TangentialModel& tm, const BranchForce& bf, const TState& ts, TSwitch k,
                               const double* y);
// Guards armed in this mode (at most 2), written to out; returns the count.
int tangential_guards(const TangentialModel& tm, const BranchForce& bf, const TState& ts, const double* y, TGuard* out);

}  // namespace luding::integrate::detail
