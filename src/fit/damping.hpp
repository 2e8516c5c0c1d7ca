#pragma once
// Damping as a fitted parameter: the coefficient of restitution e of eq. (10) ↔ γ_n.
// e is what users measure and what DEM inputs take (coefficientRestitution); γ_n is what the law
// uses. γ_n follows k1 (eq. 10), so a free e is re-evaluated with the fitted k1.
#include <cmath>

#include "model/damping.hpp"
#include "model/params.hpp"

namespace luding::fit {

// Inverse of eq. (10) (model/damping.hpp).
inline double restitution_from_gamma(double gamma_n, double m_eff, double k1) {
  return model::restitution_from_gamma(gamma_n, m_eff, k1);
}

// eq. (10) at the law's current k1.
inline void set_restitution(model::LawParams& law, double e, double m_eff) {
  law.gamma_n = model::gamma_from_restitution(e, m_eff, law.k1);
}

}  // namespace luding::fit
