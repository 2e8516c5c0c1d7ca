#pragma once
// Where each branch ends (docs/model.md eq. 5, 6, 8) and the linear force on each branch.
// The SAME table drives the GSL event loop (integrate/) and the root bracketing of the exact
// solver (analytic/), so the two cannot disagree on where a branch changes.
#include "branch.hpp"
#include "history.hpp"
#include "params.hpp"

namespace luding::model {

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

struct Guard {
  Switch kind = Switch::contact;
  int direction = -1;  // +1: g crosses from < 0 to ≥ 0; −1: from > 0 to ≤ 0
  Branch next = Branch::separated;
};
struct Guards {
  Guard list[6];
  int count = 0;
};

// The guards armed while moving on branch b with committed history h.
Guards guards(const LawParams& p, const History& h, Branch b);

// Value of a switching function at state (δ, δ'); gamma is the damping in force (force_zero).
double switch_value(const LawParams& p, const History& h, Switch s, double delta, double delta_dot,
                    double gamma);

// History while moving on branch b: loading tracks δmax = δ, the adhesive branch / dent tracks
// the reset of eq. (6) A2 (fixed_k2 has no continuous meaning: its dt → 0 limit is consistent).
History history_on_branch(const LawParams& p, const History& committed, Branch b, double delta);

// History committed when guard g fires at overlap δ (contact switches clear it).
History commit(const LawParams& p, const History& committed, Branch from, const Guard& g,
               double delta);

// Branch entered through the closing contact (δ ↑ 0) and through the range (δ ↓ −δc / ↑ −δc).
Branch branch_outside(const LawParams& p);

}  // namespace luding::model
