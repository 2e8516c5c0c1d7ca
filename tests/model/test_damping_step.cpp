// The inverse of eq. (10) (model::restitution_from_gamma, used by the fit and the DEM export) and
// the fixed step of Verlet and the replays (model::fixed_step, model::contact_period).
#include <catch2/catch.hpp>

#include <cmath>

#include "model/damping.hpp"
#include "model/time_step.hpp"

using namespace luding::model;

TEST_CASE("restitution_from_gamma inverts eq. (10)", "[damping]") {
  const double m = 2.6e-6, k1 = 1e3;
  for (double e : {0.01, 0.3, 0.5, 0.9, 0.999})
    CHECK(restitution_from_gamma(gamma_from_restitution(e, m, k1), m, k1) == Approx(e).epsilon(1e-13));
  CHECK(restitution_from_gamma(0.0, m, k1) == 1.0);                      // undamped
  CHECK(restitution_from_gamma(2.0 * std::sqrt(m * k1), m, k1) == 0.0);  // ζ = 1: critical
  CHECK(restitution_from_gamma(3.0 * std::sqrt(m * k1), m, k1) == 0.0);  // overdamped
  // ζ = 1/√(1 + π²): e = exp(−π ζ/√(1 − ζ²)) = exp(−1).
  const double zeta = 1.0 / std::sqrt(1.0 + M_PI * M_PI);
  CHECK(restitution_from_gamma(2.0 * zeta * std::sqrt(m * k1), m, k1) == Approx(std::exp(-1.0)).epsilon(1e-14));
}

TEST_CASE("fixed_step is dt when given, else t_c/N on kp", "[damping]") {
  CHECK(contact_period(1.0, M_PI * M_PI) == Approx(1.0).epsilon(1e-15));  // π √(1/π²) = 1
  const double m = 2.6e-6, kp = 5e3;
  CHECK(fixed_step(1e-7, 50, m, kp) == 1e-7);
  CHECK(fixed_step(0.0, 50, m, kp) == contact_period(m, kp) / 50);
  CHECK(fixed_step(0.0, 20, m, kp) * 20 == Approx(M_PI * std::sqrt(m / kp)).epsilon(1e-15));
}
