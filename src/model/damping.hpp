#pragma once
// Viscous damping of the normal contact: eq. (10) and the Legendre law eq. (11).
#include <cmath>

#include "params.hpp"

namespace luding::model {

// eq. (10): γ_n = 2 √(m* k1) |ln e| / √(π² + ln² e); e = 1 gives 0, e → 0 gives 2 √(m* k1).
inline double gamma_from_restitution(double e, double m_eff, double k1) {
  if (!(e > 0.0)) return 2.0 * std::sqrt(m_eff * k1);
  const double le = std::log(e);
  return 2.0 * std::sqrt(m_eff * k1) * std::fabs(le) / std::sqrt(M_PI * M_PI + le * le);
}

// eq. (10) inverted: ζ = γ_n/(2 √(m* k1)), e = exp(−π ζ/√(1 − ζ²)); γ_n = 0 gives 1, ζ ≥ 1
// (critical damping or more) gives 0.
inline double restitution_from_gamma(double gamma_n, double m_eff, double k1) {
  const double zeta = gamma_n / (2.0 * std::sqrt(m_eff * k1));
  if (!(zeta < 1.0)) return 0.0;
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

// eq. (11): St = m* |v_n| / (6 π μf R*²).
inline double stokes_number(const Viscous& v, const Pair& pair, double speed) {
  return pair.m_eff * std::fabs(speed) / (6.0 * M_PI * v.fluid_viscosity * pair.r_eff * pair.r_eff);
}

// eq. (11): e(St) = e_max exp(−St_c / St); St → 0 gives e → 0.
inline double legendre_restitution(const Viscous& v, double st) {
  if (!(st > 0.0)) return 0.0;
  return v.max_restitution * std::exp(-v.critical_stokes / st);
}

// Damping coefficient at normal speed |δ'| (viscous on) or the constant γ_n (viscous off).
inline double damping_at(const LawParams& p, const Pair& pair, double speed) {
  if (!p.viscous.on) return p.gamma_n;
  return gamma_from_restitution(legendre_restitution(p.viscous, stokes_number(p.viscous, pair, speed)), pair.m_eff,
                                p.k1);
}

}  // namespace luding::model
