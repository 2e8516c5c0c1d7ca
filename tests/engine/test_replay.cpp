// The engine method dem:<code> (engine/replay.hpp): a DEM code's replay closed by the house
// ledger — events, the energy balance of the fixed-step scheme, capture from the motion.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

#include "dem/law.hpp"
#include "engine/collide.hpp"
#include "engine/replay.hpp"
#include "model/time_step.hpp"
#include "section5.hpp"

using namespace luding;

namespace {
// Two 1 mm glass-like spheres (ρ = 2500 kg/m³), k1 = 1e3 N/m, kp = 5 k1, φf = 0.05, the code's
// own damping γ [N s/m]; N steps per contact period on kp.
dem::ReplaySetup pair_setup(dem::Code code, double kc, double gamma, double v0, double n = 50) {
  dem::ReplaySetup s;
  const double r = 1e-3, m = 4.0 / 3.0 * M_PI * r * r * r * 2500.0;
  s.m1 = s.m2 = m;
  s.r1 = s.r2 = r;
  s.v0 = v0;
  s.law.code = code;
  s.law.k1 = 1e3;
  s.law.kp = 5e3;
  s.law.kc = kc;
  s.law.phi_f = 0.05;
  s.law.a12 = r;  // 2R* of two equal spheres
  s.law.gamma_n = gamma;
  s.dt = model::contact_period(dem::effective_mass(s), s.law.kp) / n;
  return s;
}

// Seeded random two-sphere setups (1 mm, ρ = 2500 kg/m³) of a code, for the capture test: k1,
// kp/k1, kc/k1, φf, v0 log-uniform over wide ranges, e in [0.6, 0.95] (undamped every fifth,
// k % 5 == 0), f0 where the code has it, 8 … 58 steps per period on kp. The draws are in a fixed
// order, so a seed is a fixed sample.
struct RandomSetups {
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{0.0, 1.0};
  explicit RandomSetups(unsigned seed) : rng(seed) {}
  double logu(double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); }
  dem::ReplaySetup next(dem::Code code, int k) {
    const double r = 0.001, mass = 4.0 * M_PI / 3.0 * r * r * r * 2500.0;
    model::LawParams p;
    p.k1 = logu(300, 3e4);
    p.kp = p.k1 * logu(1.5, 8);
    p.kc = p.k1 * logu(0.2, 3);
    p.phi_f = logu(0.02, 0.3);
    p.a12 = r;
    const double e = 0.6 + 0.35 * u(rng), le = std::log(e);
    p.gamma_n = k % 5 == 0 ? 0.0 : 2.0 * std::sqrt(0.5 * mass * p.k1) * std::fabs(le) / std::sqrt(M_PI * M_PI + le * le);
    dem::Params d;
    d.code = code;
    d.a12 = r;
    if (dem::has_f0(d.code)) p.f0 = -logu(1e-5, 1e-3);
    dem::ReplaySetup s;
    s.law = dem::with_law(d, p);
    s.m1 = s.m2 = mass;
    s.r1 = s.r2 = r;
    s.x1 = -r;
    s.v0 = logu(1e-4, 0.05);
    s.dt = model::fixed_step(0.0, 8.0 + 50.0 * u(rng), 0.5 * mass, p.kp);
    return s;
  }
};

double balance(const model::CollisionResult& r) { return engine::dem_unbalanced_energy(r) / r.energy.impact; }
}  // namespace

TEST_CASE("dem replay: an exit closes the ledger, impact = rebound + plastic + viscous", "[engine][replay]") {
  for (dem::Code code : {dem::Code::mercurydpm, dem::Code::liggghts_luding, dem::Code::yade, dem::Code::aspherix}) {
    CAPTURE(dem::code_name(code));
    const model::CollisionResult r = engine::replay(pair_setup(code, 2e3, 4e-3, 2.0));
    REQUIRE_FALSE(r.stuck);
    CHECK(std::string(r.solver.method) == std::string("dem:") + dem::code_name(code));
    // The trapezoid over the routine calls is the scheme's own kinetic-energy change: the
    // balance holds to round-off (VV and leapfrog), not to the O(dt²) of the step.
    CHECK(std::fabs(balance(r)) < 1e-12);
    CHECK(r.energy.rebound == Approx(0.5 * r.energy.impact * 2.0 * r.restitution * r.restitution).epsilon(1e-12));
    CHECK(r.energy.plastic > 0.0);  // the hysteresis loop
    CHECK(r.energy.viscous > 0.0);  // the dashpot
    REQUIRE(r.events.size() >= 3);
    CHECK(r.events.front().kind == model::EventKind::contact_start);
    CHECK(r.events.back().kind == model::EventKind::separation);
    CHECK(r.solver.events == long(r.events.size()));
  }
}

TEST_CASE("dem replay: undamped and elastic, the work is the hysteresis loop alone", "[engine][replay]") {
  const model::CollisionResult r = engine::replay(pair_setup(dem::Code::liggghts_hysteresis, 0.0, 0.0, 2.0));
  REQUIRE_FALSE(r.stuck);
  CHECK(r.energy.viscous == Approx(0.0).margin(1e-12 * r.energy.impact));
  CHECK(r.energy.plastic == Approx(r.energy.impact - r.energy.rebound).epsilon(1e-10));
}

TEST_CASE("dem replay: a pair that turns back inwards is captured there, not after 100 t_c", "[engine][replay]") {
  // kc = 2 k1, e ≈ 0.9, v0 = 0.6 m/s: inside the sticking window of docs/dialects.md.
  // liggghts-hysteresis (consistent reset, which only dissipates): the turn decides.
  const dem::ReplaySetup s = pair_setup(dem::Code::liggghts_hysteresis, 2e3, 4.85e-3, 0.6);
  const model::CollisionResult r = engine::replay(s);
  REQUIRE(r.stuck);
  CHECK(r.restitution == 0.0);
  CHECK(std::isnan(r.contact_time));
  const double tc = dem::contact_period(s, s.law.k1);
  CHECK(r.solver.steps * s.dt < 5 * tc);
  CHECK(r.events.back().kind == model::EventKind::stuck);
  // It rests where its line's force vanishes, inside the contact, with the stored energy left.
  REQUIRE(std::isfinite(r.rest_overlap));
  CHECK(r.rest_overlap > 0.0);
  CHECK(r.rest_overlap < r.max_overlap);
  CHECK(r.energy.left >= 0.0);
  // Velocity Verlet's kinetic energy at a full step lacks dt² F²/(8 m*) of its shadow energy
  // while a force F acts (zero at an exit): exactly what the balance leaves at the capture.
  const double f = r.events.back().force, m = dem::effective_mass(s);
  CHECK(engine::dem_unbalanced_energy(r) == Approx(-s.dt * s.dt * f * f / (8 * m)).margin(1e-12 * r.energy.impact));
  // Woo never resets: its pair sticks at 2 m/s too (docs/dialects.md), and its ledger balances.
  const model::CollisionResult w = engine::replay(pair_setup(dem::Code::woo, 2e3, 4.85e-3, 2.0));
  REQUIRE(w.stuck);
  CHECK(std::fabs(balance(w)) < 1e-12);  // leapfrog: the kicks are the trapezoid, with its two ends
}

TEST_CASE("dem replay: the force-free dent stops a damped pair where the scheme's decay says", "[engine][replay]") {
  // kc = 0, no f0, heavy damping: MercuryDPM's dashpot acts in the dent (f_hys = 0).
  const dem::ReplaySetup s = pair_setup(dem::Code::mercurydpm, 0.0, 8e-2, 2.0);
  const model::CollisionResult r = engine::replay(s);
  REQUIRE(r.stuck);
  REQUIRE(std::isfinite(r.rest_overlap));
  CHECK(r.rest_overlap > 0.0);
  CHECK(r.rest_overlap < r.residual_overlap);  // inside the dent δ < δ0
  CHECK(r.energy.left == 0.0);
  // Checked against the replay run on: the same code with the capture stopped is the rest point.
  dem::Kinematics k = dem::replay_steps(s, 20000);
  const double far = s.r1 + s.r2 - (k.x2 - k.x1);
  CHECK(far == Approx(r.rest_overlap).epsilon(1e-9));
}

TEST_CASE("dem replay: phases average e over the step grid and keep the spread", "[engine][replay]") {
  const dem::ReplaySetup s = pair_setup(dem::Code::liggghts_luding, 2e3, 4e-3, 2.0, 12);
  const model::CollisionResult avg = engine::replay_phases_result(s, 16);
  CHECK(avg.phases.count == 16);
  CHECK(avg.phases.min <= avg.restitution);
  CHECK(avg.restitution <= avg.phases.max);
  CHECK(avg.phases.max - avg.phases.min > 1e-4);
  CHECK(avg.exit_velocity == avg.restitution * s.v0);
  CHECK(avg.restitution == engine::replay_phases(s, 16).mean);
}

TEST_CASE("engine::collide with dem on is the replay (method dem:<code>)", "[engine][replay]") {
  model::LawParams p = testing::sticking_law();  // k1 = 1e3, kp = 5 k1, kc = 2 k1, φf = 0.05, a12 = 1 mm
  p.gamma_n = 4e-3;
  engine::SolverConfig c;
  c.dem.on = true;
  c.dem.setup = pair_setup(dem::Code::yade, 0.0, 0.0, 1.0);
  c.dem.steps_per_period = 20;
  model::Scene s;
  s.pair.m_eff = dem::effective_mass(c.dem.setup);
  s.approach_speed = 2.0;
  CHECK(engine::resolve_method(p, s, c) == "dem:yade");
  const model::CollisionResult r = engine::collide(p, s, c);
  CHECK(std::string(r.solver.method) == "dem:yade");
  dem::ReplaySetup by_hand = c.dem.setup;
  by_hand.law = dem::with_law(by_hand.law, p);
  by_hand.v0 = 2.0;
  by_hand.dt = model::contact_period(s.pair.m_eff, p.kp) / 20;
  CHECK(r.restitution == engine::replay(by_hand).restitution);
  c.dem.on = false;
  CHECK(std::string(engine::collide(p, s, c).solver.method) == "exact");
}

TEST_CASE("dem replay: a pair called captured is still in contact after 100 t_c of plain steps", "[engine][replay]") {
  // The capture test on the code's line (engine/replay_loop.hpp on_line, at turns and every 5 t_c)
  // against the code's own steps run on (dem::replay_steps): on seeded random setups of every
  // code — many sticking, damped and undamped, coarse and fine steps — no pair the engine calls
  // stuck leaves the interaction range within 100 contact periods after its first contact.
  RandomSetups draw(18);
  int stuck = 0;
  for (int c = 0; c < 7; ++c)
    for (int k = 0; k < 40; ++k) {
      const dem::ReplaySetup s = draw.next(static_cast<dem::Code>(c), k);
      model::CollisionResult res;
      try {
        res = engine::replay(s);
      } catch (const std::runtime_error&) {
        continue;  // the non-Singh codes' limit is an error, not a capture
      }
      if (!res.stuck) continue;
      ++stuck;
      const double tc = dem::contact_period(s, s.law.k1);
      const long n = static_cast<long>(s.start_gap / (s.v0 * s.dt) + 101.0 * tc / s.dt) + 1;
      const dem::Kinematics end = dem::replay_steps(s, n);
      INFO("code " << dem::code_name(s.law.code) << " k1 " << s.law.k1 << " kp " << s.law.kp << " kc " << s.law.kc
                   << " v0 " << s.v0 << " dt " << s.dt);
      CHECK(end.x2 - end.x1 < s.r1 + s.r2);  // still overlapping: it never separated
    }
  INFO(stuck << " captured replays");
  CHECK(stuck >= 20);  // the sample exercises capture (29 of the 280 setups)
}
