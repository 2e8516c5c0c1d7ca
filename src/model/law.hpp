#pragma once
// The Luding normal force law, docs/model.md eq. (2)–(8). Pure functions of (params, history, δ).
#include "branch.hpp"
#include "history.hpp"
#include "params.hpp"

namespace luding::model {

// eq. (3), (4): k2(δmax) and δ0(δmax), with convention A1 beyond δ*.
Line unloading_line(const LawParams& p, double delta_max);

// eq. (5): overlap where the line meets the adhesive branch, δmin = k2 δ0 / (k2 + kc).
double delta_min(const LawParams& p, const Line& l);

// eq. (6) A2 `consistent`: the δmax whose line passes through (δ, −kc δ).
double consistent_reset(const LawParams& p, double delta);
// eq. (6) A2 `fixed_k2`: δmax' = (k2 + kc) δ / (k2 − k1) with the current k2 (one DEM step);
// needs current.dk > 0.
double fixed_k2_reset(const LawParams& p, const Line& current, double delta);
// The reset the conventions ask for (none: δmax unchanged).
double adhesive_reset(const LawParams& p, const History& h, double delta);

struct HysteresisResult {
  double force = 0.0;  // f_hys [N]
  Branch branch = Branch::separated;
  History next;       // state after this evaluation (commit it only for accepted steps)
  bool peak = false;  // δ reached a new maximum in this evaluation (loading / plastic_limit)
};

// eq. (5), (6): hysteretic force at overlap δ given the history. δ ≤ 0 clears the history.
HysteresisResult hysteretic_force(const LawParams& p, const History& h, double delta);

// eq. (8): non-contact force for δ ≤ 0 (zero beyond −δc, and when f0 = 0 or δc = 0).
double non_contact_force(const LawParams& p, double delta);

// eq. (7) (+ (8) for δ ≤ 0): total normal force, repulsive positive. delta_dot = δ' = −v_n.
double total_normal_force(const LawParams& p, double f_hys, double delta, double delta_dot, double gamma_n);

}  // namespace luding::model
