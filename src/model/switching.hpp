#pragma once
// Where each branch ends (docs/model.md eq. 5, 6, 8) and the linear force on each branch.
// The SAME table drives the GSL event loop (integrate/) and the root bracketing of the exact
// solver (analytic/), so the two cannot disagree on where a branch changes.
#include <cmath>

#include "branch.hpp"
#include "event.hpp"
#include "history.hpp"
#include "params.hpp"

namespace luding::model {

// The non-contact force of eq. (8) exists (f0 ≠ 0 over a range δc > 0): the interaction starts
// and ends at δ = −δc instead of δ = 0.
inline bool has_non_contact(const LawParams& p) { return p.delta_c > 0.0 && p.f0 != 0.0; }
// LIGGGHTS limitForce acts: F_n < 0 is clipped to 0, which only matters without any attraction.
inline bool clipping(const LawParams& p) { return p.conv.limit_force && cohesionless(p); }

// On every branch F_n = k δ + c + γ δ', so m* δ'' + γ δ' + k δ = −c (numerics: linear oscillator).
struct LinearForce {
  double k = 0.0;
  double c = 0.0;
  double gamma = 0.0;
};
LinearForce branch_force(const LawParams& p, const History& h, Branch b, double gamma);

// Switching functions g(δ, δ'); a branch ends where its armed g crosses zero in `direction`.
enum class Switch {
  turning,        // g = δ'             (loading → unloading, turn on the adhesive branch)
  reload,         // g = δ − δmax       (un/reloading line → loading line), δ − δ* on the kp line
  adhesion,       // g = δ − δmin       (line → adhesive branch, or the dent δ0 when kc = 0)
  plastic_limit,  // g = δ − δ*         (loading → kp line, kp_line convention)
  contact,        // g = δ              (contact opens / closes)
  range,          // g = δ + δc         (enter / leave the non-contact range)
  force_zero      // g = F_n            (limitForce clips F_n < 0 to 0)
};
const char* switch_name(Switch s);

// Level switches are g = δ − L (all but turning and force_zero, which depend on δ', F_n).
inline bool is_level(Switch s) { return s != Switch::turning && s != Switch::force_zero; }

struct Guard {
  Switch kind = Switch::contact;
  int direction = -1;  // +1: g crosses from < 0 to ≥ 0; −1: from > 0 to ≤ 0
  Branch next = Branch::separated;
};
// Most guards armed on one branch: the number of switching functions (enumerators of Switch),
// since a branch arms each at most once.
inline constexpr int kSwitchCount = static_cast<int>(Switch::force_zero) + 1;
struct Guards {
  Guard list[kSwitchCount];
  int count = 0;
};

// The guards armed while moving on branch b with committed history h.
Guards guards(const LawParams& p, const History& h, Branch b);

// Value of a switching function at state (δ, δ'); gamma is the damping in force (force_zero).
double switch_value(const LawParams& p, const History& h, Switch s, double delta, double delta_dot, double gamma);

// The level L of a level switch (is_level) with history h: L = −g(0), exact, where δ − g(δ) would
// lose the digits of a small L (δmin ~ 1e-13 δ*) to the round-off of a large δ. +0 for contact.
double level(const LawParams& p, const History& h, Switch s);

// Two overlaps are on the same level when they differ by less than this (64 ulp of their size):
// the round-off of a reset or of the arithmetic that put the state on the level.
inline double level_tolerance(double level, double delta) {
  constexpr double kUlpsOnLevel = 64.0;
  constexpr double kDoubleEpsilon = 0x1p-52;  // DBL_EPSILON (model/ includes only <cmath>)
  return kUlpsOnLevel * kDoubleEpsilon * (std::fabs(level) + std::fabs(delta));
}

// The event reported when guard g fires on branch `from`: contact and range crossings by their
// direction, a turn that ends a compression (loading, kp line) is a peak, a turn that stays on
// the line a turning point, anything else a branch change.
EventKind event_of(const Guard& g, Branch from);

// History while moving on branch b: loading tracks δmax = δ, the adhesive branch / dent tracks
// the reset of eq. (6) A2 (fixed_k2 has no continuous meaning: its dt → 0 limit is consistent).
History history_on_branch(const LawParams& p, const History& committed, Branch b, double delta);

// History committed when guard g fires at overlap δ (contact switches clear it).
History commit(const LawParams& p, const History& committed, Branch from, const Guard& g, double delta);

// Branch entered through the closing contact (δ ↑ 0) and through the range (δ ↓ −δc / ↑ −δc).
Branch branch_outside(const LawParams& p);
// Overlap where a collision starts and ends (t = 0 where the interaction begins): −δc with the
// non-contact force, else 0.
inline double start_level(const LawParams& p) { return has_non_contact(p) ? -p.delta_c : 0.0; }
// Branch of an overlap δ ≤ 0 itself: non_contact inside the range −δc < δ ≤ 0, else separated.
inline Branch branch_outside(const LawParams& p, double delta) {
  return has_non_contact(p) && delta > -p.delta_c ? Branch::non_contact : Branch::separated;
}

}  // namespace luding::model
