// The rigid_body engine (integrate/rigid_body.hpp, docs/oblique.md): head-on it is the normal law
// of every other engine (the exact solver is the yardstick); oblique, it tends to fixed_normal as
// the line of centres turns less; frictionless, the orbital angular momentum and the energy
// ledger are conserved; the issue-22 figure (the first-contact e_n falls at 80°).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "analytic/collide.hpp"
#include "cases.hpp"
#include "integrate/collide.hpp"
#include "integrate/rigid_body.hpp"
#include "model/damping.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
model::RigidBody sphere(double m, double r) { return {m, r, 0.4 * m * r * r}; }
// m* = 1 in both geometries, and m_t = 2/7 (solid spheres): a sphere m = 1, R = 0.25 on a wall,
// or two spheres m = 2, radius R (R* = R/2).
model::Scene rigid(double v0, double angle, bool wall, double radius = 0.5) {
  model::Scene s = scene(v0);
  s.kinematics = model::Kinematics::rigid_body;
  s.angle_deg = angle;
  if (wall) {
    s.body_i = sphere(1.0, 0.25);
    s.tangential.lever_i = 0.25 / s.body_i.inertia;
  } else {
    s.pair.r_eff = 0.5 * radius;
    s.body_i = s.body_j = sphere(2.0, radius);
    s.tangential.lever_i = s.tangential.lever_j = radius / s.body_i.inertia;
  }
  s.tangential.m_t = 2.0 / 7.0;
  s.tangential.k_t = 100.0 * 2 / 7;
  return s;
}
model::Scene fixed(model::Scene s) {
  s.kinematics = model::Kinematics::fixed_normal;
  return s;
}
double ledger_gap(const model::CollisionResult& r) {
  const model::Energy& e = r.energy;
  return (e.impact - (e.rebound + e.plastic + e.viscous + e.friction + e.left)) / e.impact;
}
integrate::GslOptions tight() {
  integrate::GslOptions o;
  o.rel_tol = 1e-13;
  o.abs_tol = 1e-16;
  return o;
}
}  // namespace

TEST_CASE("rigid_body head-on is the normal law: the exact solver's e, t_c, delta_max", "[rigid_body]") {
  // Head-on the normal never turns and no tangential force acts: the two-body equations reduce to
  // m* δ'' = −F_n on both geometries. Every standard case that separates.
  for (const Case& c : standard_cases()) {
    const model::CollisionResult ex = analytic::collide(c.p, c.s);
    if (ex.stuck || (c.p.viscous.on && c.p.conv.stokes == model::StokesMode::local)) continue;
    for (bool wall : {true, false}) {
      INFO(c.name << (wall ? " (wall)" : " (two spheres)"));
      model::Scene s = rigid(c.s.approach_speed, 0.0, wall);
      s.pair = c.s.pair;
      const model::CollisionResult r = integrate::collide_rigid_body(c.p, s, tight());
      CHECK_THAT(r.restitution, WithinAbs(ex.restitution, 1e-12));
      CHECK_THAT(r.contact_time, WithinRel(ex.contact_time, 1e-11));
      CHECK_THAT(r.max_overlap, WithinRel(ex.max_overlap, 1e-11));
      CHECK(r.events.size() == ex.events.size());
      CHECK(std::isnan(r.restitution_tangential));
      CHECK(std::isnan(r.rebound_angle_deg));
      CHECK(std::fabs(ledger_gap(r)) < 1e-9);
    }
  }
}

TEST_CASE("rigid_body on a wall is fixed_normal: the wall's normal never turns", "[rigid_body]") {
  for (double mu : {0.0, 0.1, 0.5, double(INFINITY)}) {
    INFO("mu " << mu);
    model::Scene s = rigid(0.1, 40.0, true);
    s.tangential.mu = mu;
    const model::CollisionResult r = integrate::collide_rigid_body(table(30), s, tight());
    const model::CollisionResult f = integrate::collide_gsl(table(30), fixed(s), tight());
    CHECK(r.normal_turn_deg == 0.0);
    CHECK_THAT(r.restitution, WithinAbs(f.restitution, 1e-10));
    CHECK_THAT(r.restitution_tangential, WithinAbs(f.restitution_tangential, 1e-9));
    CHECK_THAT(r.spin_out_i, WithinRel(f.spin_out_i, 1e-8));  // the same sign convention
    CHECK_THAT(r.energy.friction, WithinAbs(f.energy.friction, 1e-10 * f.energy.impact));
    CHECK(std::fabs(ledger_gap(r)) < 1e-9);
  }
}

TEST_CASE("rigid_body two spheres tend to fixed_normal as the normal turns less", "[rigid_body]") {
  // Radius ×10 at fixed m*, k1: the turn v_t t_c/(2R) falls ×10, and so does the difference.
  double last_diff = INFINITY, last_turn = INFINITY;
  for (double radius : {0.5, 5.0, 50.0, 500.0}) {
    model::Scene s = rigid(0.1, 60.0, false, radius);
    s.tangential.mu = 0.3;
    const model::CollisionResult r = integrate::collide_rigid_body(table(30), s, tight());
    const model::CollisionResult f = integrate::collide_gsl(table(30), fixed(s), tight());
    const double diff = std::fabs(r.restitution - f.restitution) + std::fabs(r.restitution_tangential -
                                                                               f.restitution_tangential);
    const double turn = std::fabs(r.normal_turn_deg);
    std::printf("rigid_body vs fixed_normal: R %g turn %.4g deg |de_n|+|de_t| %.3g\n", radius, turn, diff);
    CHECK(turn < 0.2 * last_turn);
    CHECK(diff < 0.2 * last_diff);
    last_diff = diff, last_turn = turn;
  }
  CHECK(last_diff < 1e-3);
}

TEST_CASE("rigid_body frictionless: orbital angular momentum and the energy ledger", "[rigid_body]") {
  // μ = 0: no torque, so the spins stay 0 and the orbital angular momentum m* d (g·t) is kept;
  // at separation d = R_i + R_j as at first contact, so g_out·t1 = g_in·t0 (the separation-frame
  // rebound angle and e_n give g_out·t1).
  for (double angle : {20.0, 45.0, 80.0}) {
    INFO("angle " << angle);
    model::Scene s = rigid(0.1, angle, false);
    s.tangential.mu = 0.0;
    model::LawParams p = table(30);
    p.gamma_n = 1.0;
    const model::CollisionResult r = integrate::collide_rigid_body(p, s, tight());
    CHECK(r.spin_out_i == 0.0);
    CHECK(r.energy.friction == 0.0);
    const double turn = r.normal_turn_deg * M_PI / 180.0, vt = std::tan(angle * M_PI / 180.0);
    const double gn1_in = std::cos(turn) - vt * std::fabs(std::sin(turn));  // g_in·n1 (v_n = 1)
    const double gt1_out = std::tan(r.separation.rebound_angle_deg * M_PI / 180.0) * r.separation.restitution *
                           std::fabs(gn1_in);
    CHECK(turn != 0.0);
    CHECK_THAT(std::fabs(gt1_out), WithinRel(vt, 1e-10));
    CHECK(std::fabs(ledger_gap(r)) < 1e-9);
  }
  // With friction and tangential damping the ledger still closes (friction > 0).
  model::Scene s = rigid(0.1, 45.0, false);
  s.tangential.mu = 0.2;
  s.tangential.gamma_t = 0.5;
  const model::CollisionResult r = integrate::collide_rigid_body(table(30), s, tight());
  CHECK(r.energy.friction > 0.0);
  CHECK(std::fabs(ledger_gap(r)) < 1e-9);
}

TEST_CASE("issue 22 figure: at 80 degrees the first-contact e_n drops below head-on", "[rigid_body]") {
  // Two spheres R = 1 mm, ρ = 2500 kg/m³ (dialects.md §10's pair), k1 = 1000 N/m, kp/k1 = 5,
  // kc = 0, φf = 0.05, e = 0.8, μ = 0, |v| = 1 m/s at 80° from the normal. The real codes give
  // 0.200 against 0.591 head-on (issue 22); the continuum limit is stated in docs/oblique.md.
  const double m = 2500 * 4.0 / 3.0 * M_PI * 1e-9, ms = m / 2;
  model::LawParams p;
  p.k1 = 1000, p.kp = 5000, p.kc = 0, p.phi_f = 0.05, p.a12 = 2e-3;
  p.gamma_n = model::gamma_from_restitution(0.8, ms, p.k1);
  model::Scene s;
  s.pair = {ms, 0.5e-3};
  s.kinematics = model::Kinematics::rigid_body;
  s.body_i = s.body_j = sphere(m, 1e-3);
  s.approach_speed = std::cos(80 * M_PI / 180);
  const model::CollisionResult head = integrate::collide_rigid_body(p, s, {});
  s.angle_deg = 80;
  const model::CollisionResult r = integrate::collide_rigid_body(p, s, {});
  std::printf("issue 22 figure: head-on e_n %.6f, 80 deg e_n %.6f (separation frame %.6f), turn %.3f deg\n",
              head.restitution, r.restitution, r.separation.restitution, r.normal_turn_deg);
  CHECK(r.restitution < 0.6 * head.restitution);
  CHECK(std::fabs(r.normal_turn_deg) > 1.0);
}

// Capture (docs/oblique.md "Capture"): decided from the energy bound, never by the time-out.
namespace {
// What a capture fills, as the head-on engines' (model::Ledger::capture) and fixed_normal's.
void check_captured(const model::CollisionResult& r) {
  CHECK(r.stuck);
  CHECK(r.restitution == 0.0);
  CHECK(r.exit_velocity == 0.0);
  CHECK(std::isnan(r.contact_time));
  CHECK(std::isnan(r.restitution_tangential));
  CHECK(std::isnan(r.rebound_angle_deg));
  CHECK(std::isnan(r.separation.restitution));
  CHECK(r.events.back().kind == model::EventKind::stuck);
  CHECK(r.energy.rebound == 0.0);
  CHECK(r.energy.left > 0.0);
  CHECK(std::fabs(ledger_gap(r)) < 1e-9);
}
}  // namespace

TEST_CASE("rigid_body captures an adhesive pair on a wall; a little faster it separates", "[rigid_body][capture]") {
  // On a wall the normal motion is the head-on one exactly (δ'' = −F_n): kc = 100 at v_n = 0.35 is
  // inside the exact solver's sticking window, 0.4 above it. At 30° with μ = 0.3 (and ∞) the
  // engine reports the exact solver's orbit; before the capture rule it was a time-out error.
  const model::LawParams p = table(100);
  const model::CollisionResult ex = analytic::collide(p, scene(0.35));
  REQUIRE(ex.stuck);
  REQUIRE(!analytic::collide(p, scene(0.4)).stuck);
  for (double mu : {0.3, double(INFINITY)}) {
    INFO("mu " << mu);
    model::Scene s = rigid(0.35, 30.0, true);
    s.tangential.mu = mu;
    const model::CollisionResult r = integrate::collide_rigid_body(p, s, {});
    check_captured(r);
    REQUIRE(r.orbit);
    CHECK_THAT(r.orbit_low, WithinRel(ex.orbit_low, 1e-8));
    CHECK_THAT(r.orbit_high, WithinRel(ex.orbit_high, 1e-8));
    CHECK_THAT(r.max_overlap, WithinRel(ex.max_overlap, 1e-8));
    s.approach_speed = 0.4;
    const model::CollisionResult faster = integrate::collide_rigid_body(p, s, {});
    CHECK(!faster.stuck);
    CHECK(faster.restitution > 0.0);
  }
  // Damped (γ_n = 1): the normal motion comes to the exact solver's rest; the sphere keeps rolling
  // (its tangential energy stays in `left`, the ledger closes).
  model::LawParams damped = p;
  damped.gamma_n = 1.0;
  const model::CollisionResult ex_d = analytic::collide(damped, scene(0.35));
  REQUIRE(std::isfinite(ex_d.rest_overlap));
  model::Scene s = rigid(0.35, 30.0, true);
  s.tangential.mu = 0.3;
  const model::CollisionResult r = integrate::collide_rigid_body(damped, s, {});
  check_captured(r);
  CHECK(!r.orbit);
  CHECK_THAT(r.rest_overlap, WithinRel(ex_d.rest_overlap, 1e-8));
  CHECK(r.energy.left > ex_d.energy.left);
}

TEST_CASE("rigid_body head-on capture is the exact solver's around the sticking window", "[rigid_body][capture]") {
  // Angle 0, kc = 100 (onset v_s1 = 0.15625, cases.hpp) undamped and damped (γ_n = 1: rest at
  // δeq): the same stuck flag as the exact solver at each velocity, the same orbit or rest.
  for (double gamma : {0.0, 1.0})
    for (double v : {0.15, 0.155, 0.157, 0.16, 0.25, 0.35, 0.4, 0.5})
      for (bool wall : {true, false}) {
        INFO("gamma " << gamma << " v " << v << (wall ? " wall" : " two spheres"));
        model::LawParams p = table(100);
        p.gamma_n = gamma;
        model::Scene s = rigid(v, 0.0, wall);
        s.pair = scene(v).pair;
        const model::CollisionResult ex = analytic::collide(p, scene(v));
        const model::CollisionResult r = integrate::collide_rigid_body(p, s, tight());
        REQUIRE(r.stuck == ex.stuck);
        if (!ex.stuck) continue;
        CHECK(r.orbit == ex.orbit);
        if (ex.orbit) {
          CHECK_THAT(r.orbit_low, WithinRel(ex.orbit_low, 1e-9));
          CHECK_THAT(r.orbit_high, WithinRel(ex.orbit_high, 1e-9));
        } else {
          CHECK_THAT(r.rest_overlap, WithinRel(ex.rest_overlap, 1e-9));
        }
        CHECK(std::fabs(ledger_gap(r)) < 1e-9);
      }
}

TEST_CASE("rigid_body captures two spheres by the energy bound, orbiting (mu 0) and with friction", "[rigid_body][capture]") {
  // Two spheres at 10°, kc = 100, γ_n = 1: the orbit exchanges energy with δ (−ℓ²/d³), so the
  // bound δ ∈ {U ≤ E} is all that is claimed (orbit_low/high enclose the exact head-on orbit's
  // δeq); at v_n = 0.5 the pair separates. μ = 0 keeps ℓ (the pair orbits for ever); μ = 0.3, ∞
  // dissipate the orbit by slip / spin it up.
  model::LawParams p = table(100);
  p.gamma_n = 1.0;
  const double eq = analytic::collide(p, scene(0.35)).rest_overlap;
  REQUIRE(std::isfinite(eq));
  for (double mu : {0.0, 0.3, double(INFINITY)}) {
    INFO("mu " << mu);
    model::Scene s = rigid(0.35, 10.0, false);
    s.tangential.mu = mu;
    const model::CollisionResult r = integrate::collide_rigid_body(p, s, {});
    check_captured(r);
    REQUIRE(r.orbit);
    CHECK(r.orbit_low < eq);
    CHECK(r.orbit_high > eq);
    CHECK(r.events.back().overlap >= r.orbit_low);  // the decision state lies inside its own bound
    CHECK(r.events.back().overlap <= r.orbit_high);
    if (mu == 0.0) CHECK(r.energy.friction == 0.0);
    s.approach_speed = 0.5;
    CHECK(!integrate::collide_rigid_body(p, s, {}).stuck);
  }
}

TEST_CASE("rigid_body without a proof of capture is still an error, not stuck", "[rigid_body][capture]") {
  // Two undamped spheres at 30° with μ = 0.3 at kc = 100, v_n = 0.25 (the exact solver's sticking
  // orbit): slip dissipates, yet the rolling pair keeps more energy than the line's depth, so the
  // bound never holds; the time-out says no capture was proven.
  const model::LawParams p = table(100);
  REQUIRE(analytic::collide(p, scene(0.25)).stuck);
  model::Scene s = rigid(0.25, 30.0, false);
  s.tangential.mu = 0.3;
  CHECK_THROWS_WITH(integrate::collide_rigid_body(p, s, {}), Catch::Matchers::Contains("no capture was proven"));
}

TEST_CASE("rigid_body runs on every GSL stepper (the implicit ones with its Jacobian)", "[rigid_body]") {
  // The implicit steppers need ∂f/∂y (central differences of the right-hand side); before it
  // was supplied, msbdf crashed. Each agrees with rk8pd within its order's reach at rel_tol 1e-8.
  model::Scene s = rigid(0.1, 60.0, false);
  s.tangential.mu = 0.3;
  const model::CollisionResult ref = integrate::collide_rigid_body(table(30), s, {});
  for (const std::string& name : integrate::gsl_steppers()) {
    INFO(name);
    integrate::GslOptions o;
    o.stepper = *integrate::stepper_by_name(name);
    o.rel_tol = 1e-8;  // the low-order steppers take ~1e5 steps at 1e-10
    const model::CollisionResult r = integrate::collide_rigid_body(table(30), s, o);
    const double tol = name == "rk1imp" || name == "rk2" || name == "rk2imp" ? 1e-3 : 1e-5;
    CHECK_THAT(r.restitution, WithinAbs(ref.restitution, tol));
    CHECK_THAT(r.restitution_tangential, WithinAbs(ref.restitution_tangential, tol));
  }
}

