// Every GSL odeiv2 stepper finishes every standard regime with the exact solver's event
// sequence; accuracy follows the stepper's order at the requested tolerance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"

using namespace luding;
using namespace itest;

TEST_CASE("the stepper list", "[steppers]") {
  const std::vector<std::string> s = integrate::gsl_steppers();
  for (const char* name : {"rk2", "rk4", "rkf45", "rkck", "rk8pd", "msadams", "msbdf", "rk4imp",
                           "rk2imp", "rk1imp", "bsimp"}) {
    CHECK(std::find(s.begin(), s.end(), name) != s.end());
  }
  CHECK(s.size() == 11);
}

namespace {
// Same outcome and event sequence as the exact solver, accuracy `tol` on e_n and δmax.
void check_stepper(const std::string& name, double rel_tol, double tol) {
  integrate::GslOptions o;
  o.stepper = name;
  o.rel_tol = rel_tol;
  for (const Case& c : standard_cases()) {
    INFO(name << ": " << c.name);
    const model::CollisionResult r = integrate::collide_gsl(c.p, c.s, o);
    const model::CollisionResult x = analytic::collide(c.p, c.s);
    REQUIRE(r.stuck == x.stuck);
    REQUIRE(r.events.size() == x.events.size());
    for (std::size_t i = 0; i < x.events.size(); ++i) {
      CHECK(r.events[i].kind == x.events[i].kind);
      CHECK(r.events[i].branch == x.events[i].branch);
    }
    CHECK(std::fabs(r.restitution - x.restitution) <= tol);
    CHECK(rel(r.max_overlap, x.max_overlap) <= tol);
    CHECK(std::string(r.solver.method) == name);
  }
}
}  // namespace

TEST_CASE("explicit steppers finish the standard regimes", "[steppers]") {
  for (const char* name : {"rk2", "rk4", "rkf45", "rkck", "rk8pd", "msadams"}) check_stepper(name, 1e-10, 1e-6);
}

TEST_CASE("implicit steppers finish the standard regimes", "[steppers]") {
  for (const char* name : {"msbdf", "rk4imp", "bsimp"}) check_stepper(name, 1e-10, 1e-6);
}

TEST_CASE("rk2imp finishes the standard regimes", "[steppers]") { check_stepper("rk2imp", 1e-10, 1e-6); }

TEST_CASE("rk1imp finishes the standard regimes", "[steppers]") {
  // Implicit Euler (order 1) needs ~1e6 steps at 1e-10: run it at 1e-5 to keep the test short
  // (error ~ √tol).
  check_stepper("rk1imp", 1e-5, 5e-3);
}
