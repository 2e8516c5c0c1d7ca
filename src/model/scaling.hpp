#pragma once
// The scaled variables of one collision (numerics.md), shared by the exact solver and the GSL
// loop: τ = t/T with T = √(m*/k1), x = δ/D with D = v0 T, v = δ'/v0 = dx/dτ, forces in k1 D,
// energies in m* v0² (= k1 D²). In these units the loading line is x'' = −x.
// Damping has two scaled forms, both stated here:
//   gamma_unit() = m*/T = √(m* k1): g = γ/gamma_unit() is the coefficient of the scaled ODE
//     x'' + g x' + (k/k1) x = ... (the GSL right-hand side);
//   ratio_unit() = 2 √(m* k1): η = γ/ratio_unit() is the damping ratio of the loading line
//     (η = 1 critical), the exact solver's closed forms x'' + 2 η x' + ... .
#include <cmath>

namespace luding::model {

struct Scaling {
  double T = 1.0, D = 1.0, v0 = 1.0, m = 1.0, k1 = 1.0;
  double force_unit() const { return k1 * D; }
  double energy_unit() const { return m * v0 * v0; }
  double gamma_unit() const { return m / T; }
  double ratio_unit() const { return 2.0 * std::sqrt(m * k1); }
};

// m* [kg], k1 [N/m], v0 > 0 the approach speed [m/s].
inline Scaling make_scaling(double m_eff, double k1, double v0) {
  Scaling sc;
  sc.m = m_eff;
  sc.k1 = k1;
  sc.v0 = v0;
  sc.T = std::sqrt(sc.m / sc.k1);
  sc.D = sc.v0 * sc.T;
  return sc;
}

}  // namespace luding::model
