// Bracketed safeguarded Halley/Newton (analytic/roots.hpp): machine precision, few evaluations, and
// still convergent where Newton alone fails (flat slope at a multiple root).
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>

#include "analytic/roots.hpp"

using namespace luding::analytic;

TEST_CASE("simple root to machine precision in a few evaluations", "[roots]") {
  long evals = 0;
  auto f = [](double t) { return Jet{t * t * t - 2.0, 3.0 * t * t, 6.0 * t}; };
  const double r = increasing_root(f, 0.0, -2.0, 2.0, 6.0, evals);
  CHECK(std::fabs(r - std::cbrt(2.0)) <= 2 * DBL_EPSILON * std::cbrt(2.0));
  CHECK(evals <= 6);
}

TEST_CASE("root at a turning point (zero slope) by bisection", "[roots]") {
  // (t − 1)³ has a triple root: f is known to ~1e-16 only, so t to ~(1e-16)^(1/3).
  long evals = 0;
  auto f = [](double t) {
    return Jet{std::pow(t - 1.0, 3), 3.0 * (t - 1.0) * (t - 1.0), 6.0 * (t - 1.0)};
  };
  const double r = increasing_root(f, 0.0, -1.0, 3.0, 8.0, evals);
  CHECK(std::fabs(r - 1.0) < 1e-5);
  CHECK(evals < 400);
}

TEST_CASE("root at the bracket end is returned exactly", "[roots]") {
  long evals = 0;
  auto f = [](double t) { return Jet{t - 1.0, 1.0, 0.0}; };
  CHECK(increasing_root(f, 0.0, -1.0, 1.0, 0.0, evals) == 1.0);
  CHECK(evals == 0);
}
