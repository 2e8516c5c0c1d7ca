#pragma once
// Damping as a fitted parameter: the coefficient of restitution e of eq. (10) ↔ γ_n.
// e is what users measure and what DEM inputs take (coefficientRestitution); γ_n is what the law
// uses. γ_n follows k1 (eq. 10), so a free e is re-evaluated with the fitted k1.
#include <cmath>

#include "model/damping.hpp"
#include "model/params.hpp"

namespace luding::fit {

// Inverse of eq. (10): ζ = γ_n / (2 √(m* k1)), e = exp(−π ζ / √(1 − ζ²)); ζ ≥ 1 (critical
// damping or more) gives 0. γ_n = 0 gives 1.
inline double restitution_from_gamma(double gamma_n, double m_eff, double k1) {
  const double zeta = gamma_n / (2.0 * std::sqrt(m_eff * k1));
  if (!(zeta < 1.0)) return 0.0;
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

// eq. (10) at the law's current k1.
inline void set_restitution(model::LawParams& law, double e, double m_eff) {
  law.gamma_n = model::gamma_from_restitution(e, m_eff, law.k1);
}

}  // namespace luding::fit
