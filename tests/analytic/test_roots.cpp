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
  auto f = [](double t) { return Jet{std::pow(t - 1.0, 3), 3.0 * (t - 1.0) * (t - 1.0), 6.0 * (t - 1.0)}; };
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

TEST_CASE("a converged Halley step is returned unevaluated, still to machine precision", "[roots]") {
  // f = e^t − 2 on [0, 1], root ln 2. With f''' known the cubic error bound of the last Halley
  // step decides convergence: fewer evaluations, same accuracy as without it.
  long with = 0, without = 0;
  auto f3 = [](double t) {
    const double e = std::exp(t);
    return Jet{e - 2.0, e, e, e};
  };
  auto f2 = [](double t) {
    const double e = std::exp(t);
    return Jet{e - 2.0, e, e};
  };
  const double r3 = increasing_root(f3, 0.0, -1.0, 1.0, M_E - 2.0, with, 0.67);
  const double r2 = increasing_root(f2, 0.0, -1.0, 1.0, M_E - 2.0, without, 0.67);
  CHECK(std::fabs(r3 - std::log(2.0)) <= 2 * DBL_EPSILON * std::log(2.0));
  CHECK(std::fabs(r2 - std::log(2.0)) <= 2 * DBL_EPSILON * std::log(2.0));
  CHECK(with < without);
}

TEST_CASE("converged_step refuses large steps and unconverged error bounds", "[roots]") {
  // f' = f'' = f''' = 1 here: Halley's bound |1/4 − 1/6| |step|³, Newton's step²/2; 1/2 ulp
  // of 1 is 1.1e-16.
  const Jet f{1e-3, 1.0, 1.0, 1.0};
  CHECK_FALSE(converged_step(f, 1e-3, 1.0, 1e-5));       // step above `tiny`
  CHECK_FALSE(converged_step(f, 1e-4, 1.0, 1e-3));       // 8e-14 left
  CHECK(converged_step(f, 1e-6, 1.0, 1e-3));             // 8e-20 left
  const Jet newton{1e-3, 1.0, 1.0};                      // f''' unknown: Newton's bound
  CHECK_FALSE(converged_step(newton, 1e-7, 1.0, 1e-3));  // 5e-15 left
  CHECK(converged_step(newton, 1e-9, 1.0, 1e-3));        // 5e-19 left
}
