// Oblique impacts, model.md eq. (12): the tangential contact in its two limits with closed
// forms — sticking (μ → ∞: a linear oscillator of mass m_t and stiffness k_t during the normal
// contact) and sliding (small μ: the Coulomb impulse μ ∫ F_n dt) — and the one-way coupling
// (the normal motion does not see the tangential one).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cases.hpp"
#include "integrate/collide.hpp"

using namespace luding;
using namespace itest;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Solid sphere (m = 1, R = 0.25) on a wall: m* = m, I = 2/5 m R², m_t = 1/(1/m + R²/I) = 2/7.
model::Scene oblique(double v0, double angle, double kt, double mu, double gamma_t = 0.0) {
  model::Scene s = scene(v0);
  s.angle_deg = angle;
  s.tangential.m_t = 2.0 / 7.0;
  s.tangential.lever_i = 1.0 / (0.4 * 0.25);  // R/I
  s.tangential.k_t = kt;
  s.tangential.gamma_t = gamma_t;
  s.tangential.mu = mu;
  return s;
}
double event_time(const model::CollisionResult& r, model::Branch b) {
  for (const model::Event& e : r.events)
    if (e.branch == b) return e.t;
  return NAN;
}
}  // namespace

TEST_CASE("sticking limit: u = u_in cos(w_t t) during the contact", "[oblique]") {
  // μ = ∞: m_t u' = −k_t ξ, ξ' = u from ξ = 0: u_out = u_in cos(ω_t t_c), ω_t = √(k_t/m_t), so
  // e_t = −cos(ω_t t_c). A contact shorter than 3/4 of a tangential period reverses u (e_t > 0)
  // iff a quarter period π/(2 ω_t) is shorter than the contact; longer contacts oscillate on.
  for (double kt : {100.0, 100.0 * 2 / 7, 5.0, 1.0}) {
    INFO("k_t " << kt);
    const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(0.1, 30, kt, INFINITY));
    const double wt = std::sqrt(kt * 3.5), u_in = 0.1 * std::tan(M_PI / 6);
    CHECK_THAT(r.restitution_tangential, WithinAbs(-std::cos(wt * r.contact_time), 1e-9));
    if (wt * r.contact_time < 1.5 * M_PI) CHECK((r.restitution_tangential > 0) == (M_PI / (2 * wt) < r.contact_time));
    const double u_out = -r.restitution_tangential * u_in;
    CHECK_THAT(r.spin_out_i, WithinRel(10.0 * (2.0 / 7.0) * (u_out - u_in), 1e-12));  // (R/I) m_t Δu
    CHECK(r.spin_out_j == 0.0);
    // The spring's energy is lost when the contact opens: friction = ½ m_t (u_in² − u_out²).
    CHECK_THAT(r.energy.friction, WithinRel(0.5 * (2.0 / 7.0) * (u_in * u_in - u_out * u_out), 1e-9));
  }
}

TEST_CASE("sticking limit with tangential damping: the damped oscillator", "[oblique]") {
  const double kt = 100, gt = 2, mt = 2.0 / 7.0, eta = gt / (2 * mt), wd = std::sqrt(kt / mt - eta * eta);
  const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(0.1, 20, kt, INFINITY, gt));
  // u = u_in e^{−ηt} (cos ω_d t − (η/ω_d) sin ω_d t), η = γ_t/(2 m_t).
  const double t = r.contact_time;
  CHECK_THAT(r.restitution_tangential,
             WithinAbs(-std::exp(-eta * t) * (std::cos(wd * t) - eta / wd * std::sin(wd * t)), 1e-9));
}

TEST_CASE("large finite mu: the spring acts until F_C = mu |F_n| vanishes at the dent", "[oblique]") {
  // kc = 0: F_n = 0 from δ0 on (the dent), so F_C = 0 there and any finite μ lets the spring go:
  // u_out → u_in cos(ω_t t0) as μ → ∞, t0 the entry into the dent (branch `free`).
  const double kt = 100.0 * 2 / 7, wt = std::sqrt(kt * 3.5);
  const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(0.1, 30, kt, 1e8));
  const double t0 = event_time(r, model::Branch::free);
  CHECK_THAT(r.restitution_tangential, WithinAbs(-std::cos(wt * t0), 1e-6));
}

TEST_CASE("sliding limit: the Coulomb impulse mu (1 + e) m* v0", "[oblique]") {
  // kc = f0 = 0, γ_t = 0, small μ: sliding throughout, F_t = −μ F_n, so
  // m_t Δu = −μ ∫ F_n dt = −μ m* (1 + e) v0 (the normal impulse), as long as u keeps its sign:
  // e_t = −u_out/u_in = −1 + μ (1 + e) v0 m*/(m_t u_in).
  for (double mu : {0.01, 0.05}) {
    const double v0 = 0.1, u_in = v0 * std::tan(M_PI / 6);
    const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(v0, 30, 100, mu));
    INFO("mu " << mu);
    CHECK_THAT(r.restitution_tangential, WithinRel(-1 + mu * (1 + r.restitution) * v0 * 3.5 / u_in, 1e-9));
  }
}

TEST_CASE("one-way coupling: the normal motion is that of the head-on impact", "[oblique]") {
  model::LawParams p = table(50);
  p.gamma_n = 2;
  const model::CollisionResult h = integrate::collide_gsl(p, scene(0.1));
  const model::CollisionResult r = integrate::collide_gsl(p, oblique(0.1, 40, 100, 0.3, 2));
  CHECK_THAT(r.restitution, WithinRel(h.restitution, 1e-9));
  CHECK_THAT(r.contact_time, WithinRel(h.contact_time, 1e-9));
  CHECK_THAT(r.max_overlap, WithinRel(h.max_overlap, 1e-9));
  CHECK(r.energy.friction > 0.0);
  CHECK(std::isnan(h.restitution_tangential));  // head-on: no tangential state, no output
  CHECK(std::isnan(h.spin_out_i));
  CHECK(h.energy.friction == 0.0);
}

TEST_CASE("oblique energy balance through stick/slip switches, every stepper", "[oblique]") {
  model::LawParams p = table(50);
  p.gamma_n = 5;
  p.f0 = -0.3;
  p.delta_c = 0.003;
  for (double v0 : {0.1, 0.6}) {
    for (const std::string& name : integrate::gsl_steppers()) {
      integrate::GslOptions o;
      o.stepper = *integrate::stepper_by_name(name);
      if (name == "rk1imp") o.rel_tol = 1e-6;
      INFO(name << " v0 " << v0);
      integrate::IntegrateReport rep;
      const model::CollisionResult r = integrate::collide_gsl(p, oblique(v0, 30, 100, 0.3, 5), o, rep);
      const model::Energy& e = r.energy;
      // impact includes ½ m_t u_in²: the tangential work changes ½ m* v_t² + ½ I ω² by ∫ F_t u dt.
      CHECK_THAT(e.impact, WithinRel(0.5 * v0 * v0 * (1 + std::pow(std::tan(M_PI / 6), 2) * 2 / 7), 1e-14));
      const double out = e.rebound + e.plastic + e.viscous + e.friction + e.left;
      CHECK(e.left == rep.energy_left);
      CHECK(std::fabs(out - e.impact) <= (name == "rk1imp" ? 1e-3 : 1e-8) * e.impact);
      CHECK(e.friction > 0.0);
    }
  }
}

TEST_CASE("stick/slip on a vanishing or grazing cone: regressions from random scenes", "[oblique]") {
  // Found by a randomized comparison: F_C ≡ 0 on the undamped adhesive branch (A = γ δ' = 0),
  // A = 0 at the adhesive turning point together with δ' = 0 (local Stokes number), the stick
  // force reaching the cone just before it collapses at the dent's edge, and a grazing touch.
  struct Scene {
    double kp, kc, phi, gamma, f0, dc;
    model::AdhesiveReset reset;
    bool viscous;
    double v0, angle, mu, kt;
  };
  const Scene scenes[] = {
      {1024.28, 68.9212, 0.0615441, 0, -0.68657, 0.0079011, model::AdhesiveReset::consistent, false, 7.49577, 17.1476,
       0.629554, 100},
      {1073.4719426238198, 29.738324064073968, 0.094613466810247751, 0, 0, 0, model::AdhesiveReset::fixed_k2, true,
       2.938590364542303, 45.567424666828096, 0.18015003268054977, 100.0 * 2 / 7},
      {1088.7202134726501, 0, 0.013513983480770484, 0, -1.4647560294534898, 0.0043350366060939897,
       model::AdhesiveReset::consistent, false, 0.046477925896630842, 48.975785987648273, 0.72509649278709876,
       100.0 * 2 / 7},
      {1144.7078933526529, 175.26147937499408, 0.012409351443324852, 0, -1.5666037435675071, 0.0048425656912066137,
       model::AdhesiveReset::fixed_k2, false, 0.01794969515129272, 25.7366617312437, 0.015415036399310666,
       100.0 * 2 / 7},
  };
  for (const Scene& c : scenes) {
    model::LawParams p = table(c.kc);
    p.kp = c.kp;
    p.phi_f = c.phi;
    p.gamma_n = c.gamma;
    p.f0 = c.f0;
    p.delta_c = c.dc;
    p.conv.adhesive_reset = c.reset;
    if (c.viscous) {
      p.viscous = {true, 0.0017567096785919578, 2.0924461403688372, 0.56392196238489078};
      p.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;
    }
    INFO("v0 " << c.v0 << " angle " << c.angle);
    model::CollisionResult r;
    REQUIRE_NOTHROW(r = integrate::collide_gsl(p, oblique(c.v0, c.angle, c.kt, c.mu)));
    const model::Energy& e = r.energy;
    CHECK(std::fabs(e.rebound + e.plastic + e.viscous + e.friction + e.left - e.impact) <= 1e-8 * e.impact);
    CHECK(r.solver.events < 2000);
  }
}

namespace {
std::vector<model::Event> mode_events(const model::CollisionResult& r) {  // copies: r may be a temporary
  std::vector<model::Event> out;
  for (const model::Event& e : r.events)
    if (e.kind == model::EventKind::stick || e.kind == model::EventKind::slip) out.push_back(e);
  return out;
}
}  // namespace

TEST_CASE("stick and slip events: the mode a contact starts in and every change", "[oblique][events]") {
  SECTION("mu = inf: sticks from contact_start to separation") {
    const auto ev = mode_events(integrate::collide_gsl(table(0), oblique(0.1, 30, 100, INFINITY)));
    REQUIRE(ev.size() == 1);
    CHECK(ev[0].kind == model::EventKind::stick);
    CHECK(ev[0].t == 0.0);
  }
  SECTION("small mu: slides throughout (the sliding limit above)") {
    const auto ev = mode_events(integrate::collide_gsl(table(0), oblique(0.1, 30, 100, 0.01)));
    REQUIRE(ev.size() == 1);
    CHECK(ev[0].kind == model::EventKind::slip);
    CHECK(ev[0].t == 0.0);
  }
  SECTION("large finite mu, kc = 0: sticks, then slips where F_C = mu |F_n| vanishes at the dent") {
    const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(0.1, 30, 100.0 * 2 / 7, 1e8));
    const auto ev = mode_events(r);
    REQUIRE(ev.size() >= 2);
    CHECK(ev[0].kind == model::EventKind::stick);
    CHECK(ev[1].kind == model::EventKind::slip);
    CHECK_THAT(ev[1].t, WithinRel(event_time(r, model::Branch::free), 1e-9));
  }
  SECTION("modes alternate, and a head-on impact has none") {
    model::LawParams p = table(50);
    p.gamma_n = 2;
    const auto ev = mode_events(integrate::collide_gsl(p, oblique(0.5, 40, 100, 0.3, 2)));
    for (std::size_t i = 1; i < ev.size(); ++i) CHECK(ev[i].kind != ev[i - 1].kind);
    CHECK(mode_events(integrate::collide_gsl(p, scene(0.5))).empty());
  }
}

// The tangential part of the trajectory (model::TangentialSample, the CSV columns of an oblique
// collide): in the sticking limit (μ = ∞, ξ = 0 at contact) it is the undamped oscillator of
// mass m_t and stiffness k_t, u = u_in cos(ω_t t), ξ = (u_in/ω_t) sin(ω_t t), F_t = −k_t ξ, with
// t from contact start (the scene starts at contact: no non-contact range). Samples inside a
// step are interpolated (cubic Hermite), hence the tolerance of 1e-4 of the amplitude.
TEST_CASE("oblique trajectory: the tangential samples follow the sticking oscillator", "[oblique]") {
  const double kt = 100, mt = 2.0 / 7.0, wt = std::sqrt(kt / mt), u_in = 0.1 * std::tan(M_PI / 6);
  integrate::GslOptions o;
  o.record_trajectory = true;
  const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(0.1, 30, kt, INFINITY), o);
  REQUIRE(r.trajectory.size() > 20);
  REQUIRE(r.tangential_trajectory.size() == r.trajectory.size());
  CHECK(r.tangential_trajectory.front().velocity == u_in);
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const model::Sample& s = r.trajectory[i];
    const model::TangentialSample& ts = r.tangential_trajectory[i];
    INFO("sample " << i << " t " << s.t << " branch " << model::branch_name(s.branch));
    if (!model::in_contact(s.branch)) {  // the spring is gone once the contact opens
      CHECK(ts.displacement == 0.0);
      CHECK(ts.force == 0.0);
      continue;
    }
    CHECK_THAT(ts.velocity, WithinAbs(u_in * std::cos(wt * s.t), 1e-4 * u_in));
    CHECK_THAT(ts.displacement, WithinAbs(u_in / wt * std::sin(wt * s.t), 1e-4 * u_in / wt));
    CHECK_THAT(ts.force, WithinAbs(-kt * ts.displacement, 1e-12 * kt * u_in / wt));
  }
  // The last sample is the exit: its u is the rebound's, −e_t u_in.
  CHECK_THAT(r.tangential_trajectory.back().velocity, WithinRel(-r.restitution_tangential * u_in, 1e-12));
}

TEST_CASE("oblique trajectory: a sliding contact stays on the Coulomb cone", "[oblique]") {
  // μ small: the contact slides throughout, F_t = −μ F_n sign(u) (kc = 0, f0 = 0: F_C = μ |F_n|).
  const double mu = 0.05;
  integrate::GslOptions o;
  o.record_trajectory = true;
  const model::CollisionResult r = integrate::collide_gsl(table(0), oblique(0.1, 30, 100, mu), o);
  REQUIRE(r.tangential_trajectory.size() == r.trajectory.size());
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const model::Sample& s = r.trajectory[i];
    if (!model::in_contact(s.branch)) continue;
    INFO("sample " << i << " t " << s.t);
    CHECK(r.tangential_trajectory[i].velocity > 0.0);
    CHECK_THAT(r.tangential_trajectory[i].force,
               WithinAbs(-mu * std::fabs(s.force), 1e-12 * std::fabs(s.force) + 1e-300));
  }
}

TEST_CASE("head-on trajectory carries no tangential part", "[oblique]") {
  integrate::GslOptions o;
  o.record_trajectory = true;
  const model::CollisionResult r = integrate::collide_gsl(table(100), scene(0.1), o);
  CHECK(!r.trajectory.empty());
  CHECK(r.tangential_trajectory.empty());
}
