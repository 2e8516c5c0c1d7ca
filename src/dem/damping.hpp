#pragma once
// Each code's damping-from-e formula, mass convention and time-step helper, as its source reads
// (docs/dialects.md "Damping and mass conventions"). All reduce to model.md eq. (10) when given
// the mass they expect; the helpers exist to show (and test) which mass that is.
#include <cmath>

namespace luding::dem {

// MercuryDPM setRestitutionCoefficient(e, mass), LinearPlasticViscoelasticNormalSpecies.cc:300-310:
// γ = −√(2 mass k1/(π² + ln² e)) ln e with mass = 2/(1/m1 + 1/m2) = 2 m* (eq. 10); e = 0: √(2 mass k1).
inline double mercury_dissipation(double e, double mass, double k1) {
  if (!(e > 0.0)) return std::sqrt(2.0 * mass * k1);
  const double le = std::log(e);
  return -std::sqrt(2.0 * mass * k1 / (M_PI * M_PI + le * le)) * le;
}

// MercuryDPM getCollisionTime(mass) = π/√(k/(½ mass) − (γ/mass)²) (k = k1).
inline double mercury_collision_time(double k, double gamma, double mass) {
  return M_PI / std::sqrt(k / (0.5 * mass) - (gamma / mass) * (gamma / mass));
}

// MercuryDPM getRestitutionCoefficient(mass) = exp(−γ/mass · t_c).
inline double mercury_restitution(double k, double gamma, double mass) {
  return std::exp(-gamma / mass * mercury_collision_time(k, gamma, mass));
}

// setCollisionTimeAndRestitutionCoefficient(tc, e, mass) (:262-277): γ = −mass ln e/tc,
// k1 = ½ mass (π² + ln² e)/tc², and it overwrites kp = k1 (the trap of docs/dialects.md).
struct MercuryStiffness {
  double k1 = 0.0, kp = 0.0, gamma = 0.0;
};
inline MercuryStiffness mercury_from_collision_time(double tc, double e, double mass) {
  const double le = std::log(e);
  const double k = 0.5 * mass * (M_PI * M_PI + le * le) / (tc * tc);
  return {k, k, -mass * le / tc};
}

// computeTimeStep(mass) = 0.02 π/√(kp/(½ mass) − (γ/mass)²) (:219-224): t_c/50 on kp.
inline double mercury_time_step(double kp, double gamma, double mass) {
  return 0.02 * mercury_collision_time(kp, gamma, mass);
}

// LIGGGHTS normal_model_luding.h:137-140: γn = √(4 m* k1/(1 + (π/ln e)²)) (eq. 10), m* = mi mj/(mi + mj).
inline double liggghts_gamma(double e, double m_eff, double k1) {
  if (!(e < 1.0)) return 0.0;
  const double q = M_PI / std::log(e);
  return std::sqrt(4.0 * m_eff * k1 / (1.0 + q * q));
}

// LIGGGHTS hooke/hysteresis k1 (normal_model_hooke_hysteresis.h:139, model.md eq. 1):
// k1 = 16/15 √R* Y* (15 m* V²/(16 √R* Y*))^(1/5), V = characteristicVelocity.
inline double hysteresis_k1(double y_eff, double r_eff, double m_eff, double v_char) {
  const double sr = std::sqrt(r_eff);
  return 16. / 15. * sr * y_eff * std::pow(15. * m_eff * v_char * v_char / (16. * sr * y_eff), 0.2);
}

// The inverse of hysteresis_k1 for one pair: Y* = (15/16) k1^(5/4) (m* V²)^(−1/4)/√R*, and the
// Young's modulus of two equal materials Y = 2 (1 − ν²) Y*.
inline double hysteresis_young(double k1, double r_eff, double m_eff, double v_char, double poisson) {
  const double y_eff = 15. / 16. * std::pow(k1, 1.25) * std::pow(m_eff * v_char * v_char, -0.25) / std::sqrt(r_eff);
  return 2.0 * (1.0 - poisson * poisson) * y_eff;
}

// Woo FrictMat.cpp:39 / L6Geom.cpp:61-66: k̂2 = E A/(l1 + l2), A = π min(r1, r2)², so the `young`
// giving k̂2 = kp is kp (l1 + l2)/(π min(l)²) (a wall has lens (r, r)).
inline double woo_young(double kp, double l1, double l2) {
  // In long double (64-bit significand on x86-64): one rounding to double at the end, so the
  // value is within an ulp of kp (l1 + l2)/(π r²), and r² of r = 1e-12 does not lose range.
  const long double r = std::fmin(l1, l2);
  return static_cast<double>(static_cast<long double>(kp) * (static_cast<long double>(l1) + l2) /
                             (3.141592653589793238462643383279502884L * r * r));
}

}  // namespace luding::dem
