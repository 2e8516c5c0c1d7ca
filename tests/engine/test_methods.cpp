// Solver defaults and method names are stated once (integrate/collide.hpp): the engine's
// configuration and its list of methods take them from there.
#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <string>

#include "engine/collide.hpp"
#include "integrate/collide.hpp"

using namespace luding;

TEST_CASE("engine::SolverConfig defaults are the integrators' defaults", "[methods]") {
  const engine::SolverConfig c;
  const integrate::GslOptions g;
  const integrate::VerletOptions v;
  CHECK(c.method == engine::Method{});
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
  CHECK(std::find(gsl.begin(), gsl.end(), std::string(integrate::stepper_name(integrate::kDefaultStepper))) !=
        gsl.end());
}

// The string is read once (io) and written back in results: every name must come back as itself,
// and distinct names must be distinct methods.
TEST_CASE("method_by_name and method_name are inverse on known_methods, and nothing else parses", "[methods]") {
  const auto& m = engine::known_methods();
  for (std::size_t i = 0; i < m.size(); ++i) {
    const std::optional<engine::Method> a = engine::method_by_name(m[i]);
    REQUIRE(a);
    CHECK(engine::method_name(*a) == m[i]);
    for (std::size_t j = 0; j < i; ++j) CHECK_FALSE(*engine::method_by_name(m[j]) == *a);
  }
  CHECK(engine::method_by_name("auto")->family == engine::MethodFamily::automatic);
  CHECK(engine::method_by_name("rk8pd")->stepper == integrate::Stepper::rk8pd);
  for (const char* bad : {"", "Exact", "rk8p", "dem:yade", "euler"}) CHECK_FALSE(engine::method_by_name(bad));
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
  CHECK(engine::resolve_method(p, s, c) == integrate::stepper_name(integrate::kDefaultStepper));
}
