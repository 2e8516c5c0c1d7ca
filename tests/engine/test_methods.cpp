// Solver defaults and method names are stated once (integrate/collide.hpp): the engine's
// configuration and its list of methods take them from there.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "engine/collide.hpp"
#include "integrate/collide.hpp"

using namespace luding;

TEST_CASE("engine::SolverConfig defaults are the integrators' defaults", "[methods]") {
  const engine::SolverConfig c;
  const integrate::GslOptions g;
  const integrate::VerletOptions v;
  CHECK(c.method == "auto");
  CHECK(c.rel_tol == g.rel_tol);
  CHECK(c.abs_tol == g.abs_tol);
  CHECK(c.steps_per_period == v.steps_per_period);
  CHECK(c.dt == v.dt);
  CHECK(g.stepper == integrate::kDefaultStepper);
}

TEST_CASE("known_methods is auto, exact, verlet and every GSL stepper, once", "[methods]") {
  const auto& m = engine::known_methods();
  const auto gsl = integrate::gsl_steppers();
  REQUIRE(m.size() == 3 + gsl.size());
  CHECK(m[0] == "auto");
  CHECK(m[1] == "exact");
  CHECK(m[2] == "verlet");
  CHECK(std::equal(gsl.begin(), gsl.end(), m.begin() + 3));
  CHECK(std::find(gsl.begin(), gsl.end(), std::string(integrate::kDefaultStepper)) != gsl.end());
}

TEST_CASE("auto falls back to the default stepper where the exact solver cannot go", "[methods]") {
  model::LawParams p;
  p.k1 = 1e5;
  p.kp = 5e5;
  p.kc = 0.0;
  p.phi_f = 0.05;
  p.a12 = 1e-3;
  model::Scene s;
  s.pair.m_eff = 1e-3;
  s.approach_speed = 0.1;
  const engine::SolverConfig c;
  CHECK(engine::resolve_method(p, s, c) == "exact");
  s.angle_deg = 30.0;  // oblique: no closed form
  CHECK(engine::resolve_method(p, s, c) == integrate::kDefaultStepper);
}
