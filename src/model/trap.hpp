#pragma once
// Capture decided from the dynamics (numerics.md "Sticking"): on an un/reloading line the motion
// is a linear oscillator m* δ'' + γ δ' + k2 (δ − δeq) = 0 whose energy never grows (γ ≥ 0). If the
// oscillation amplitude cannot reach either end of the line — the reload level above, the
// adhesion level δmin (or the dent δ0 when kc = 0) below — the pair is captured for ever:
// an undamped orbit [δeq − A, δeq + A], or rest at δeq when damped.
// Used by every engine at branch entries and turning points, so they decide `stuck` alike.
#include <cmath>

#include "branch.hpp"
#include "history.hpp"
#include "law.hpp"
#include "params.hpp"
#include "switching.hpp"

namespace luding::model {

// Relative width admitted for grazing orbits by every engine (the exact solver's trap_rel_tol,
// the GSL loop's; Verlet widens it to its discrete energy error): round-off of the orbit bounds.
inline constexpr double kTrapRelTol = 1e-12;

struct Trap {
  bool trapped = false;
  double low = NAN, high = NAN;  // orbit bounds (undamped)
  double rest = NAN;             // rest overlap δeq (damped)
};

// rel_tol admits grazing orbits: after a turn on the adhesive branch (consistent reset) or a
// loading peak, an undamped orbit touches its line's end with δ' = 0 exactly.
inline Trap trap_on_line(const LawParams& p, const History& h, Branch b, double delta, double delta_dot, double m_eff,
                         double gamma, double rel_tol) {
  Trap t;
  if (b != Branch::unloading && b != Branch::plastic_limit) return t;
  const bool kp_line = p.conv.above_plastic_limit == AbovePlasticLimit::kp_line;
  const bool elastic_core = kp_line && (b == Branch::plastic_limit || h.delta_max >= delta_star(p));
  const Line l = unloading_line(p, elastic_core ? delta_star(p) : h.delta_max);
  const double eq = l.delta0 - p.f0 / l.k2;  // F_n = k2 (δ − δ0) + f0 = 0
  const double amp = std::sqrt((delta - eq) * (delta - eq) + m_eff * delta_dot * delta_dot / l.k2);
  const double top = elastic_core ? INFINITY : h.delta_max;  // the kp line never ends above
  const double bottom = p.kc > 0.0 ? delta_min(p, l) : l.delta0;
  const double tol = rel_tol * (l.delta0 + amp);
  if (clipping(p)) return t;  // clipping below δ0: the line is left
  if (eq - amp < bottom - tol || eq + amp > top + tol) return t;
  t.trapped = true;
  if (gamma > 0.0) {
    t.rest = eq;
  } else {
    t.low = eq - amp;
    t.high = eq + amp;
  }
  return t;
}

// Reset `none` (model.md A2): the adhesive branch (or the dent, kc = 0) keeps the line, so the
// potential is fixed. From rest at δ below δmin the motion reaches δmin with m* u² = 2 ∫ (kc δ −
// f0) dδ and climbs the line to δeq + √((δmin − δeq)² + u²/k2), δeq = δ0 − f0/k2; unless that
// reaches the line's top (reload), the pair is captured: undamped, a periodic orbit through both
// branches [δ, high]; damped, rest at δeq after infinitely many passes (`rest`).
inline Trap trap_through_adhesion(const LawParams& p, const History& h, double delta, double gamma, double rel_tol) {
  Trap t;
  if (p.conv.adhesive_reset != AdhesiveReset::none || clipping(p)) return t;
  const Line l = unloading_line(p, h.delta_max);
  const double dmin = delta_min(p, l), eq = l.delta0 - p.f0 / l.k2;
  const double mu2 = p.kc * (dmin * dmin - delta * delta) - 2.0 * p.f0 * (dmin - delta);  // m* u²
  const double high = eq + std::sqrt((dmin - eq) * (dmin - eq) + mu2 / l.k2);
  const bool core = p.conv.above_plastic_limit == AbovePlasticLimit::kp_line && h.delta_max >= delta_star(p);
  const double top = core ? INFINITY : h.delta_max;
  if (!(high <= top + rel_tol * (l.delta0 + high))) return t;
  t.trapped = true;
  t.low = delta;
  t.high = high;
  if (gamma > 0.0) t.rest = eq;
  return t;
}

}  // namespace luding::model
