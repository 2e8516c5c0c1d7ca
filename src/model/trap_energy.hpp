#pragma once
// Capture of a pair that also carries energy outside its normal motion (docs/oblique.md
// "Capture"): tangential and orbital motion, spins, a tangential spring. While the normal force
// stays on an un/reloading line it is conservative, F = k2 (δ − δeq) (+ damping), with potential
// U = ½ k2 (δ − δeq)²; if the total mechanical energy E = ½ m* δ'² + U + E_other never grows
// (damping and slip only dissipate), then ½ m* δ'² ≤ E − U(δ) for ever, so δ stays in
// {U ≤ E}: the interval trap_on_line bounds for the normal rate δ'_eff = √(δ'² + 2 E_other/m*).
// If it lies inside the line's ends, the line is never left and the pair never separates.
#include <cmath>

#include "trap.hpp"

namespace luding::model {

// The normal rate that carries `other` [J] besides ½ m* δ'² (other ≥ 0; round-off below 0 is 0).
inline double energy_rate(double delta_dot, double other, double m_eff) {
  return std::sqrt(delta_dot * delta_dot + 2.0 * std::fmax(other, 0.0) / m_eff);
}

// The bounds [low, high] of δ for all later times (orbit bounds of trap_on_line, undamped:
// the motion inside need not be periodic, and no rest point is claimed).
inline Trap trap_with_energy(const LawParams& p, const History& h, Branch b, double delta, double delta_dot,
                             double other, double m_eff, double rel_tol) {
  return trap_on_line(p, h, b, delta, energy_rate(delta_dot, other, m_eff), m_eff, 0.0, rel_tol);
}

}  // namespace luding::model
