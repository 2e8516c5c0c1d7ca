#pragma once
// Scenes shared by the integrate tests and the comparison of two results (GSL against the exact
// solver of analytic/, which is independent: closed form per branch, its own root finding).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "model/collision.hpp"
#include "model/params.hpp"
#include "section5.hpp"

namespace itest {

using namespace luding;

// model.md §5 parameters with m* = 1 (tests/section5.hpp); kc = 100 → sticking onset
// v_s1 = v* k1 (k1 + kc)/(kc (kp − k1)) = 0.15625.
using luding::testing::scene;
using luding::testing::table;

struct Case {
  std::string name;
  model::LawParams p;
  model::Scene s;
};

// The regimes the brief lists: kc = 0 below/above δ*, kc > 0 bouncing, sticking (orbit and rest),
// both conventions above δ*, damped, f0 with a non-contact range (rebound and capture),
// limitForce, the impact Stokes number, the damped dent, reset none (capture through the adhesive
// branch), an overdamped creep.
inline std::vector<Case> standard_cases() {
  std::vector<Case> c;
  auto add = [&](const std::string& n, model::LawParams p, double v0) { c.push_back({n, p, scene(v0)}); };
  add("kc0 below v*", table(0), 0.1);
  add("kc0 above v*", table(0), 0.5);
  add("kc bouncing", table(100), 0.1);
  add("kc sticking orbit", table(100), 0.25);
  add("kp_line above v*", table(100), 0.5);
  model::LawParams k1u = table(100);
  k1u.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;
  add("k1_unbounded above v*", k1u, 0.5);
  model::LawParams damped = table(30);
  damped.gamma_n = 2;
  add("damped rebound", damped, 0.1);
  model::LawParams damped_stick = table(50);
  damped_stick.gamma_n = 5;
  add("damped sticking at rest", damped_stick, 0.2);
  model::LawParams f0 = table(50);
  f0.f0 = -0.5;
  f0.delta_c = 0.005;
  add("f0 range rebound", f0, 0.5);
  add("f0 range capture", f0, 0.2);
  model::LawParams clip = table(0);
  clip.gamma_n = 3;
  clip.conv.limit_force = true;
  add("limit_force", clip, 0.1);
  model::LawParams visc = table(30);
  visc.viscous = {true, 2e-3, 0.5, 0.9};
  visc.conv.stokes = model::StokesMode::impact;
  add("viscous impact Stokes", visc, 0.2);
  model::LawParams dent = table(0);
  dent.gamma_n = 8;
  add("damped dent crossed", dent, 0.1);
  dent.gamma_n = 12;
  add("damped dent stops", dent, 0.1);
  model::LawParams none = table(100);
  none.conv.adhesive_reset = model::AdhesiveReset::none;
  add("reset none: orbit through adhesion", none, 0.25);
  none.gamma_n = 1;
  add("reset none: damped rest", none, 0.25);
  model::LawParams creep = table(30);
  creep.gamma_n = 60;  // > 2 √(m* kp) = 44.7: every line overdamped
  add("overdamped creep", creep, 0.3);
  return c;
}

// Relative difference, absolute below `floor`.
inline double rel(double a, double b, double floor = 1e-300) {
  return std::fabs(a - b) / std::fmax(std::fabs(b), floor);
}

// Same outcome, same event sequence (kind and branch), event times / overlaps and every scalar
// within tol (relative to the natural scale of each quantity).
inline void check_agrees(const model::CollisionResult& r, const model::CollisionResult& x, double tol) {
  REQUIRE(r.stuck == x.stuck);
  REQUIRE(r.events.size() == x.events.size());
  const double t_end = x.events.back().t, d_scale = x.max_overlap;
  for (std::size_t i = 0; i < x.events.size(); ++i) {
    INFO("event " << i << " " << model::event_name(x.events[i].kind));
    CHECK(r.events[i].kind == x.events[i].kind);
    CHECK(r.events[i].branch == x.events[i].branch);
    CHECK(std::fabs(r.events[i].t - x.events[i].t) <= tol * t_end);
    CHECK(std::fabs(r.events[i].overlap - x.events[i].overlap) <= tol * d_scale);
  }
  CHECK(rel(r.restitution, x.restitution, 1.0) <= tol);
  CHECK(rel(r.max_overlap, x.max_overlap) <= tol);
  CHECK(rel(r.max_force, x.max_force) <= tol);
  CHECK(std::fabs(r.residual_overlap - x.residual_overlap) <= tol * d_scale);
  if (!x.stuck) CHECK(rel(r.contact_time, x.contact_time) <= tol);
  CHECK(r.orbit == x.orbit);
  if (x.orbit) {
    CHECK(std::fabs(r.orbit_low - x.orbit_low) <= tol * d_scale);
    CHECK(std::fabs(r.orbit_high - x.orbit_high) <= tol * d_scale);
  }
  if (std::isfinite(x.rest_overlap)) CHECK(std::fabs(r.rest_overlap - x.rest_overlap) <= tol * d_scale);
  const double e = x.energy.impact;
  CHECK(std::fabs(r.energy.plastic - x.energy.plastic) <= tol * e);
  CHECK(std::fabs(r.energy.viscous - x.energy.viscous) <= tol * e);
  CHECK(std::fabs(r.energy.rebound - x.energy.rebound) <= tol * e);
}

}  // namespace itest
