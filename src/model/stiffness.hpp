#pragma once
// Elastic stiffness from material data, docs/model.md §1 and eq. (1).
#include <cmath>

namespace luding::model {

// Y* = [(1 − ν_i²)/Y_i + (1 − ν_j²)/Y_j]^−1; a rigid partner passes compliance 0.
// The tangential spring of a rolling-consistent contact, k_t = 2/7 k1 (conventions
// `tangential_stiffness: two_sevenths`; the exports' tangential stiffness).
inline constexpr double two_sevenths(double k1) { return 2.0 / 7.0 * k1; }

inline double compliance(double youngs, double poisson) { return (1.0 - poisson * poisson) / youngs; }
inline double effective_modulus(double compliance_i, double compliance_j) {
  return 1.0 / (compliance_i + compliance_j);
}

// eq. (1): k1 = (16/15) Y* √R* [15 m* V² / (16 Y* √R*)]^(1/5), the linear spring that reaches
// the Hertz maximum overlap at impact speed V.
inline double k1_from_characteristic_velocity(double y_eff, double r_eff, double m_eff, double v) {
  const double a = y_eff * std::sqrt(r_eff);
  return 16.0 / 15.0 * a * std::pow(15.0 * m_eff * v * v / (16.0 * a), 0.2);
}

}  // namespace luding::model
