// eq. (1) and (10).
#include <catch2/catch.hpp>
#include <cmath>

#include "model/damping.hpp"
#include "model/stiffness.hpp"

using namespace luding::model;
using Catch::Matchers::WithinRel;

TEST_CASE("k1 from the characteristic velocity, eq. (1)", "[stiffness]") {
  // Issue example: Y = 5e6 Pa, ν = 0.45, R = 1.5 mm, ρ = 2500 kg/m³ sphere pair, V = 2 m/s.
  const double r = 1.5e-3, m = 2500.0 * 4.0 / 3.0 * M_PI * r * r * r;
  const double c = compliance(5e6, 0.45);
  const double k1 = k1_from_characteristic_velocity(effective_modulus(c, c), r / 2, m / 2, 2.0);
  CHECK_THAT(k1, WithinRel(1378.10, 1e-5));
}

TEST_CASE("gamma_n from the restitution coefficient, eq. (10)", "[damping]") {
  CHECK(gamma_from_restitution(1.0, 2.0, 50.0) == 0.0);
  const double m = 2.0, k = 50.0, e = 0.6;
  const double g = gamma_from_restitution(e, m, k);
  // Damped linear oscillator: e = exp(−η π / ω_d), η = γ/(2m), ω_d = √(k/m − η²).
  const double eta = g / (2 * m), wd = std::sqrt(k / m - eta * eta);
  CHECK_THAT(std::exp(-eta * M_PI / wd), WithinRel(e, 1e-14));
  CHECK_THAT(gamma_from_restitution(0.0, m, k), WithinRel(2 * std::sqrt(m * k), 1e-15));
}

TEST_CASE("Legendre law, eq. (11)", "[damping]") {
  Viscous v{true, 1e-3, 10.0, 0.9};
  Pair pair{1e-5, 1e-3};
  const double st = stokes_number(v, pair, 1.0);
  CHECK_THAT(st, WithinRel(1e-5 / (6 * M_PI * 1e-3 * 1e-6), 1e-15));
  CHECK_THAT(legendre_restitution(v, st), WithinRel(0.9 * std::exp(-10.0 / st), 1e-15));
  CHECK(legendre_restitution(v, 0.0) == 0.0);
}
