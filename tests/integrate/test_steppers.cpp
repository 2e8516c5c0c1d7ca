// Every GSL odeiv2 stepper finishes every standard regime with the exact solver's event
// sequence; accuracy follows the stepper's order at the requested tolerance.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"

using namespace luding;
using namespace itest;

TEST_CASE("the stepper list", "[steppers]") {
  const std::vector<std::string> s = integrate::gsl_steppers();
  for (const char* name :
       {"rk2", "rk4", "rkf45", "rkck", "rk8pd", "msadams", "msbdf", "rk4imp", "rk2imp", "rk1imp", "bsimp"}) {
    CHECK(std::find(s.begin(), s.end(), name) != s.end());
  }
  CHECK(s.size() == 11);
  for (std::size_t i = 0; i < s.size(); ++i) {  // the enum and the names agree both ways
    REQUIRE(integrate::stepper_by_name(s[i]));
    CHECK(static_cast<std::size_t>(*integrate::stepper_by_name(s[i])) == i);
    CHECK(integrate::stepper_name(static_cast<integrate::Stepper>(i)) == s[i]);
  }
  CHECK_FALSE(integrate::stepper_by_name("rk8"));
}

namespace {
// Same outcome and event sequence as the exact solver, accuracy `tol` on e_n and δmax.
void check_stepper(const std::string& name, double rel_tol, double tol) {
  integrate::GslOptions o;
  o.stepper = *integrate::stepper_by_name(name);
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

namespace {
bool same_run(const model::CollisionResult& a, const model::CollisionResult& b) {
  if (a.events.size() != b.events.size()) return false;
  for (std::size_t i = 0; i < a.events.size(); ++i)
    if (a.events[i].t != b.events[i].t || a.events[i].overlap != b.events[i].overlap) return false;
  return a.restitution == b.restitution && a.max_overlap == b.max_overlap && a.stuck == b.stuck &&
         a.energy.plastic == b.energy.plastic && a.solver.steps == b.solver.steps &&
         a.solver.rhs_evaluations == b.solver.rhs_evaluations;
}
}  // namespace

// The GSL drivers are kept per thread across collisions (integrate/gsl_handles.hpp): a collision
// must not depend on what ran before it on the thread — another stepper, tolerance, the 6-dim
// oblique state — and must equal a run on a fresh thread (freshly allocated drivers), bit for bit.
TEST_CASE("pooled drivers: a collision does not depend on the thread's previous runs", "[steppers]") {
  integrate::GslOptions o;  // rk8pd, 1e-10
  integrate::GslOptions other;
  other.stepper = integrate::Stepper::msbdf;
  other.rel_tol = 1e-6;
  model::Scene oblique = scene(0.1);
  oblique.angle_deg = 30.0;
  oblique.tangential = {0.5, 100.0, 0.0, 2.0 / 7.0, 10.0, 0.0};  // μ, k_t, γ_t, m_t, R/I
  for (const Case& c : standard_cases()) {
    INFO(c.name);
    model::CollisionResult fresh;
    std::thread([&] { fresh = integrate::collide_gsl(c.p, c.s, o); }).join();
    const model::CollisionResult first = integrate::collide_gsl(c.p, c.s, o);
    (void)integrate::collide_gsl(c.p, c.s, other);
    (void)integrate::collide_gsl(table(), oblique, o);
    const model::CollisionResult again = integrate::collide_gsl(c.p, c.s, o);
    CHECK(same_run(first, fresh));
    CHECK(same_run(again, fresh));
  }
}
