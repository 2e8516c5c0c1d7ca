// What each piece adds (analytic/accounting.cpp): energies computed independently so that the
// balance is a check; viscous and plastic against closed forms; max force; contact time over
// several episodes; the recorded trajectory replayed through the force law itself.
#include <catch2/catch.hpp>
#include <cmath>

#include "analytic/closed_forms.hpp"
#include "analytic/collide.hpp"
#include "model/damping.hpp"
#include "model/law.hpp"
#include "section5.hpp"

using namespace luding;
using namespace luding::analytic;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using luding::testing::scene;
using luding::testing::table;

namespace {
double imbalance(const model::CollisionResult& r, const ExactReport& rep) {
  const model::Energy& e = r.energy;
  return (e.impact - e.rebound - e.plastic - e.viscous - e.friction - rep.energy_left) / e.impact;
}
}  // namespace

TEST_CASE("energy balance: damped, adhesive, pull-off, non-contact, stuck or not", "[accounting]") {
  struct Case {
    double kc, gamma, f0, dc, v0;
  };
  const Case cases[] = {{100, 3, 0, 0, 0.1},        {100, 3, 0, 0, 0.6},         {100, 3, -0.2, 0.004, 1.0},
                        {100, 3, -0.2, 0.004, 0.1}, {100, 0, -0.2, 0.004, 0.3},  {0, 2, 0, 0, 0.2},
                        {300, 0, 0, 0, 0.234375},   {100, 0.5, -0.5, 0.01, 0.05}};
  for (const Case& c : cases) {
    model::LawParams p = table(c.kc);
    p.gamma_n = c.gamma;
    p.f0 = c.f0;
    p.delta_c = c.dc;
    ExactReport rep;
    const model::CollisionResult r = collide(p, scene(c.v0), {}, rep);
    INFO("kc " << c.kc << " gamma " << c.gamma << " f0 " << c.f0 << " dc " << c.dc << " v0 " << c.v0 << " stuck "
               << r.stuck);
    CHECK_THAT(imbalance(r, rep), WithinAbs(0.0, 1e-12));
    CHECK(r.energy.plastic >= 0.0);
    CHECK(r.energy.viscous >= 0.0);
  }
}

TEST_CASE("viscous loss of the damped elastic contact is 1/2 m v0^2 (1 - e^2)", "[accounting]") {
  model::LawParams p = table(0);
  p.kp = p.k1 * (1 + 1e-9);
  p.gamma_n = model::gamma_from_restitution(0.6, 2.0, p.k1);
  const model::CollisionResult r = collide(p, scene(0.2, 2.0));
  // eq. (10): e = 0.6 exactly; the whole loss is viscous.
  CHECK_THAT(r.energy.viscous, WithinRel(0.5 * 2.0 * 0.04 * (1 - 0.36), 1e-12));
  CHECK_THAT(r.energy.plastic, WithinAbs(0.0, 1e-14 * r.energy.impact));
}

TEST_CASE("plastic loss of the undamped loop is W(delta_max)", "[accounting]") {
  const model::LawParams p = table();
  for (double v0 : {0.05, 0.15}) {
    const model::CollisionResult r = collide(p, scene(v0));
    CHECK_THAT(r.energy.plastic, WithinRel(closed::loop_work(p, v0 / 10), 1e-12));  // §4
    CHECK(r.energy.viscous == 0.0);
  }
}

TEST_CASE("max force of the damped elastic contact", "[accounting]") {
  model::LawParams p = table(0);
  p.kp = p.k1 * (1 + 1e-9);
  for (double e : {0.3, 0.8}) {
    p.gamma_n = model::gamma_from_restitution(e, 1.0, p.k1);
    const double v0 = 0.2, eta = p.gamma_n / 2, wd = std::sqrt(100 - eta * eta);
    // δ = C e^{−ηt} sin(ωd t), C = v0/ωd; each derivative multiplies by ω1 and shifts the phase
    // by θ = atan2(ωd, −η): F = −m δ'' = −C ω1² e^{−ηt} sin(ωd t + 2θ), extremal where
    // sin(ωd t + 3θ) = 0; or the jump γ v0 at first touch.
    const double th = std::atan2(wd, -eta), c = v0 / wd;
    double t = -3 * th / wd;
    while (t <= 0) t += M_PI / wd;
    const double f = -c * 100 * std::exp(-eta * t) * std::sin(wd * t + 2 * th);
    const model::CollisionResult r = collide(p, scene(v0));
    CHECK_THAT(r.max_force, WithinRel(std::fmax(f, p.gamma_n * v0), 1e-12));
  }
}

TEST_CASE("contact time: time with delta > 0, not the approach through the range", "[accounting]") {
  model::LawParams p = table();
  p.f0 = -0.5;
  p.delta_c = 0.01;
  const double v0 = 0.5;
  const model::CollisionResult r = collide(p, scene(v0));
  REQUIRE_FALSE(r.stuck);
  // Ramp (eq. 8), u = δ + δc: m* u'' = |f0| u/δc, u = (v0/ωn) sinh(ωn t): contact at
  // sinh(ωn t) = ωn δc/v0.
  const double wn = std::sqrt(0.5 / 0.01), t0 = std::asinh(wn * 0.01 / v0) / wn;
  REQUIRE(r.events.at(1).kind == model::EventKind::contact_start);
  CHECK_THAT(r.events[1].t, WithinRel(t0, 1e-14));
  REQUIRE(r.events.at(r.events.size() - 2).kind == model::EventKind::separation);
  CHECK_THAT(r.contact_time, WithinRel(r.events[r.events.size() - 2].t - t0, 1e-14));
  CHECK(r.events.back().kind == model::EventKind::leave_range);
}

TEST_CASE("repeated contacts inside the range until capture", "[accounting]") {
  // Out of contact with less energy than the ramp's |f0| δc/2: pulled back, contact again.
  model::LawParams p = table(20);
  p.f0 = -0.05;
  p.delta_c = 0.01;
  ExactReport rep;
  const model::CollisionResult r = collide(p, scene(0.01), {}, rep);
  int starts = 0, separations = 0;
  for (const model::Event& e : r.events) {
    if (e.kind == model::EventKind::contact_start) CHECK(++starts == separations + 1);
    if (e.kind == model::EventKind::separation) CHECK(++separations == starts);
  }
  CHECK(starts > 2);
  CHECK(r.stuck);
  CHECK(rep.energy_left < 0.0);  // a bound pair
  CHECK_THAT(imbalance(r, rep), WithinAbs(0.0, 1e-12));
}

TEST_CASE("trajectory replayed through the force law", "[accounting]") {
  // Each sample's force, minus γ δ' and f0, must be the law's f_hys along the sampled path with
  // the law's own history tracking (model::hysteretic_force, eq. 5–6).
  for (double v0 : {0.1, 0.25, 0.6}) {
    model::LawParams p = table();
    p.gamma_n = 0.5;
    p.f0 = -0.1;
    ExactOptions o;
    o.record_trajectory = true;
    o.samples_per_piece = 64;
    const model::CollisionResult r = collide(p, scene(v0), o);
    REQUIRE(r.trajectory.size() > 64);
    model::History h;
    std::size_t next_event = 0;
    for (const model::Sample& s : r.trajectory) {
      const model::HysteresisResult f = model::hysteretic_force(p, h, s.overlap);
      h = f.next;
      // At an event the branch is the one continued on; the law sees the one just left.
      bool at_event = false;
      while (next_event < r.events.size() && r.events[next_event].t <= s.t) {
        at_event = at_event || r.events[next_event].t == s.t;
        ++next_event;
      }
      if (!(s.overlap > 1e-12) || at_event) continue;
      INFO("v0 " << v0 << " t " << s.t << " branch " << model::branch_name(s.branch));
      CHECK_THAT(s.force - p.gamma_n * s.rate - p.f0, WithinAbs(f.force, 1e-9));
      CHECK(f.branch == s.branch);
    }
  }
}

TEST_CASE("solver statistics", "[accounting]") {
  const model::CollisionResult r = collide(table(), scene(0.1));
  CHECK(std::string(r.solver.method) == "exact");
  CHECK(r.solver.steps == 3);  // loading, unloading, adhesive
  CHECK(r.solver.events == static_cast<long>(r.events.size()));
}

TEST_CASE("limitForce: the clipped force never pulls", "[accounting]") {
  model::LawParams p = table(0);
  p.gamma_n = 4.0;
  p.conv.limit_force = true;
  ExactOptions o;
  o.record_trajectory = true;
  ExactReport rep;
  const model::CollisionResult r = collide(p, scene(0.2), o, rep);
  for (const model::Sample& s : r.trajectory) CHECK(s.force >= -1e-12);
  CHECK_THAT(imbalance(r, rep), WithinAbs(0.0, 1e-12));
}
