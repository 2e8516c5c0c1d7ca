#pragma once
// LIGGGHTS-PUBLIC normal models (CFDEMproject/LIGGGHTS-PUBLIC 3.8.0, 84ba3d76) and Aspherix,
// which documents the same formulas (docs/dialects.md "LIGGGHTS", "Aspherix").
#include <cmath>

#include "branches.hpp"

namespace luding::dem::detail {

using model::AdhesiveReset;
using model::Branch;

struct Hys {
  double f = 0.0;
  Branch branch = Branch::loading;
  double history = 0.0;
};

// δmax' that puts the line through (δ, −kc δ). fixed_k2 (Singh): normal_model_luding.h:169,182;
// consistent: normal_model_hooke_hysteresis.h:175-177,190-192 (the quadratic, also above δ*).
inline double reset(const Params& p, AdhesiveReset r, double k2, double delta, double history) {
  const double ds = delta_star(p);
  switch (r) {
    case AdhesiveReset::fixed_k2: return (k2 + p.kc) / (k2 - p.k1) * delta;
    case AdhesiveReset::consistent:
      return 0.5 * (delta + std::sqrt(delta * delta + 4 * ((p.k1 + p.kc) * delta * ds / (p.kp - p.k1))));
    case AdhesiveReset::none: return history;
  }
  return history;
}

// normal_model_luding.h:148-186 (and the ≥ 3.0.5 hysteresis model, which differs only in the
// reset): history ← max(history, δ) uncapped; above δ* the kp line with no k1 test (iii).
inline Hys core(const Params& p, double history, double delta, AdhesiveReset r) {
  Hys h;
  const bool peak = delta > history;
  h.history = peak ? delta : history;
  const double ds = delta_star(p);
  double k2 = 0.0, f_tmp = 0.0;
  if (h.history >= ds) {
    k2 = p.kp;
    f_tmp = k2 * (delta - ds) + p.k1 * ds;
    if (f_tmp >= -p.kc * delta) return {f_tmp, line_branch(delta, h.history, ds, peak), h.history};
  } else {
    k2 = p.k1 + (p.kp - p.k1) * h.history / ds;
    f_tmp = k2 * (delta - h.history) + p.k1 * h.history;
    if (f_tmp >= p.k1 * delta) return {p.k1 * delta, Branch::loading, h.history};
    if (f_tmp > -p.kc * delta) return {f_tmp, Branch::unloading, h.history};
  }
  return {-p.kc * delta, adhesive_branch(p), reset(p, r, k2, delta, h.history)};
}

// ≤ 3.0.4 / 2.x pair_gran_hooke_history_hysteresis.cpp: k2 = kp once δmax ≥ δ*, the line
// k2 (δ − δmax) + k1 δmax clamped to [−kc δ, k1 δ] — loading stays on k1 above δ* (i) — no reset.
inline Hys core_304(const Params& p, double history, double delta) {
  const double hist = delta > history ? delta : history;
  const double ds = delta_star(p);
  const double k2 = hist >= ds ? p.kp : p.k1 + (p.kp - p.k1) * hist / ds;
  const double f_tmp = k2 * (delta - hist) + p.k1 * hist;
  if (f_tmp >= p.k1 * delta) return {p.k1 * delta, Branch::loading, hist};
  if (f_tmp <= -p.kc * delta) return {-p.kc * delta, adhesive_branch(p), hist};
  return {f_tmp, Branch::unloading, hist};
}

// Out of contact: LIGGGHTS calls surfacesIntersect only for δ > 0; the history is cleared by
// surfacesClose (contact_distance_factor > 1, as the exports set) or the next neighbour rebuild.
inline Force assemble(const Params& p, const Hys& h, double delta_dot, double f0) {
  Force out;
  out.f_hys = h.f;
  out.branch = h.branch;
  out.next.active = true;
  out.next.delta_max = h.history;
  out.force = h.f + p.gamma_n * delta_dot + f0;  // :188-189, Fn = fHys − γn vn + f0
  return out;
}

// δ > 0, or δ = 0 against a LIGGGHTS wall (Params::touch_is_contact).
inline bool touching(const Params& p, double delta) { return delta > 0.0 || (p.touch_is_contact && delta == 0.0); }

inline Force liggghts_luding(const Params& p, const State& s, double delta, double delta_dot) {
  if (!touching(p, delta)) return {};
  Force out = assemble(p, core(p, s.delta_max, delta, traits(Code::liggghts_luding).reset), delta_dot, p.f0);
  // :191, limitForce (default on): no attraction when kc = 0 and f0 = 0.
  if (p.conv.limit_force && out.force < 0.0 && p.kc == 0.0 && p.f0 == 0.0) out.force = 0.0;
  return out;
}

inline Force liggghts_hysteresis(const Params& p, const State& s, double delta, double delta_dot) {
  if (!touching(p, delta)) return {};  // no f0, limitForce accepted but ignored (:140)
  return assemble(p, core(p, s.delta_max, delta, traits(Code::liggghts_hysteresis).reset), delta_dot, 0.0);
}

inline Force liggghts_304(const Params& p, const State& s, double delta, double delta_dot) {
  if (!(delta > 0.0)) return {};  // history cleared when r ≥ R_i + R_j
  return assemble(p, core_304(p, s.delta_max, delta), delta_dot, 0.0);
}

// Aspherix `normal luding` (manual seed-luding.txt): the LIGGGHTS formulas with f0, limitForce,
// a reset that is one of the two readings, and the linear non-contact ramp f0 (1 + δ/δc) for
// −δc < δ ≤ 0, δc = (cdf − 1)(R_i + R_j); the history is cleared there (surfacesClose).
inline Force aspherix(const Params& p, const State& s, double delta, double delta_dot) {
  if (!(delta > 0.0)) {
    Force out;
    if (p.delta_c > 0.0 && delta > -p.delta_c && p.f0 != 0.0) {
      out.force = p.f0 * (1.0 + delta / p.delta_c);
      out.branch = Branch::non_contact;
    }
    return out;
  }
  // dem.adhesive_reset: consistent or fixed_k2 (Singh's, the luding model's)
  Force out = assemble(p, core(p, s.delta_max, delta, p.conv.adhesive_reset), delta_dot, p.f0);
  if (p.conv.limit_force && out.force < 0.0 && p.kc == 0.0 && p.f0 == 0.0) out.force = 0.0;
  return out;
}

}  // namespace luding::dem::detail
