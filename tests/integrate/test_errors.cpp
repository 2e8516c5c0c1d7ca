// Failures are exceptions with context, never silent results: unknown stepper, invalid input,
// the real time limit, Verlet's step limit; and no exception ever crosses the GSL callback.
#include <catch2/catch.hpp>

#include <gsl/gsl_errno.h>

#include <cmath>
#include <stdexcept>

#include "cases.hpp"
#include "integrate/collide.hpp"
#include "integrate/ode_system.hpp"
#include "integrate/state.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::Contains;

TEST_CASE("unknown stepper and invalid input are invalid_argument", "[errors]") {
  CHECK_FALSE(integrate::stepper_by_name("euler"));  // GslOptions::stepper is one of the table's
  model::LawParams p = table();
  p.kp = 50;  // kp < k1
  CHECK_THROWS_AS(integrate::collide_gsl(p, scene(0.1)), std::invalid_argument);
  p = table();
  p.f0 = -INFINITY;
  CHECK_THROWS_AS(integrate::collide_gsl(p, scene(0.1)), std::invalid_argument);
  CHECK_THROWS_AS(integrate::collide_gsl(table(), scene(0.0)), std::invalid_argument);
  model::Scene s = scene(0.1);
  s.angle_deg = 30;  // oblique without a tangential mass
  CHECK_THROWS_AS(integrate::collide_gsl(table(), s), std::invalid_argument);
  s.tangential.m_t = 0.3;
  CHECK_THROWS_WITH(integrate::collide_verlet(table(), s), Contains("head-on"));
}

TEST_CASE("the time limit is a real error", "[errors]") {
  integrate::GslOptions o;
  o.max_time_periods = 0.01;  // the contact lasts ~0.06 periods
  CHECK_THROWS_WITH(integrate::collide_gsl(table(), scene(0.1), o), Contains("time limit"));
  integrate::VerletOptions v;
  v.max_steps = 10;
  CHECK_THROWS_WITH(integrate::collide_verlet(table(), scene(0.1), v), Contains("max_steps"));
}

TEST_CASE("a failing right-hand side returns GSL_EBADFUNC and keeps the exception", "[errors]") {
  namespace d = integrate::detail;
  d::OdeContext ctx;
  ctx.bf.branch = model::Branch::loading;
  ctx.bf.contact = true;
  ctx.bf.k = 1.0;
  ctx.bf.c = NAN;  // a broken branch force: the derivative is not finite
  gsl_odeiv2_system sys = d::make_system(ctx);
  double y[d::kHeadOnDim] = {0.1, 1.0, 0.0}, f[d::kHeadOnDim];
  CHECK(sys.function(0.0, y, f, sys.params) == GSL_EBADFUNC);
  REQUIRE(ctx.error);
  CHECK_THROWS_WITH(std::rethrow_exception(ctx.error), Contains("non-finite derivative on branch loading"));
  ctx.error = nullptr;
  ctx.bf.c = 0.0;
  CHECK(sys.function(0.0, y, f, sys.params) == GSL_SUCCESS);
  CHECK(f[d::V] == -0.1);  // x'' = −x on the loading line (scaled)
  CHECK_FALSE(ctx.error);
}
