// The method dem:<code> (replay.hpp): the code's step (dem/runner.hpp) driven to an exit or a
// capture, with the house ledger (model/ledger.hpp) taking its events, maxima and energies.
#include "replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/law.hpp"
#include "model/time_step.hpp"
#include "replay_loop.hpp"
#include "replay_oblique.hpp"
#include "replay_oblique_leapfrog.hpp"

namespace luding::engine {

namespace {
using namespace detail;

// "dem:<code>" for every code, in the order of dem::Code (the ledger keeps the pointer).
const char* method_name(Code c) {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const std::string& code : dem::code_names()) n.push_back("dem:" + code);
    return n;
  }();
  return names[static_cast<std::size_t>(c)].c_str();
}

// After advance(): an event for a branch change, then whether the run ends here (docs/cli.md
// "dem": exit, a turn back inwards, rest in the dent, the time limit of the Singh codes).
template <Code C>
bool look(const dem::Runner<C>& r, Loop& L, const Run0& k, model::Ledger& ledger, End& end, double& rest) {
  const dem::ReplaySetup& s = k.s;
  const double d = L.d, rate = L.rate;
  if (r.branch() != L.b) {
    const double te = double(dem::integrator(C) == dem::Integrator::leapfrog_force_first ? L.steps - 1 : L.steps) * s.dt;
    ledger.event(event_of(L.b, r.branch(), te, r.evaluated_at(), r.force()));
    L.b = r.branch();
  }
  if (L.touched < 0) return false;
  if (d <= k.level && rate < 0.0) return end = End::exit, true;  // apart and separating: no force again
  // Turned back inwards inside the range: no branch gives the energy back to leave.
  if (L.prev_rate < 0.0 && rate > 0.0 && (!k.singh || on_line(k, r.state(), d, rate))) return end = End::turn, true;
  // The force-free dent with the dashpot alone (f_hys = 0, no f0, no clip: F = γ δ' < 0): each
  // step multiplies the drift velocity by q = 1 − γ dt/m* (VV and leapfrog alike), so the pair
  // still moves Δ q/(1 − q) after a step of Δ: it rests inside if that leaves δ > 0.
  if (L.b == Branch::free && r.f_hys() == 0.0 && s.law.f0 == 0.0 && r.force() < 0.0 && rate < 0.0 && k.q > 0.0 &&
      k.q < 1.0) {
    const double last = dem::integrator(C) == dem::Integrator::leapfrog_force_first ? d - L.t.d : 2.0 * L.t.half_last;  // Yade calls before its drift
    rest = d + last * k.q / (1.0 - k.q);
    if (rest > 1e-12 * d) return end = End::dent, true;
  }
  // Every check_every steps a Singh pair that has not turned is tested on its line all the same.
  if (k.singh && L.steps >= L.check) {
    L.check += k.check_every;
    if (on_line(k, r.state(), d, rate)) return end = End::turn, true;
  }
  if (L.steps <= L.deadline) return false;
  if (!k.singh)
    throw std::runtime_error("dem replay: neither separated nor captured " + std::to_string(s.max_periods) +
                             " contact periods after the first contact (" + std::to_string(L.steps) + " steps)");
  return end = End::limit, true;
}

// The ledger's close: an exit, or a capture with what the pair keeps and the tail to its end.
template <Code C>
void close(const dem::Runner<C>& r, const Loop& L, const Run0& k, double u0_start, End end, double rest,
           model::Ledger& ledger) {
  const dem::ReplaySetup& s = k.s;
  const double d = L.d, rate = L.rate, m = k.m;
  const model::Work w = work<C>(k, L.t, d, u0_start);
  const double impact = 0.5 * m * s.v0 * s.v0, ke = 0.5 * m * rate * rate;
  const double te = double(dem::integrator(C) == dem::Integrator::leapfrog_force_first ? L.steps - 1 : L.steps) * s.dt;
  auto stuck = [&](const model::Kept& kept, const model::Ending& e, double tail_p, double tail_v) {
    ledger.capture(impact, {w.plastic + tail_p, w.viscous + tail_v, 0.0}, kept, e);
    ledger.event({te, EventKind::stuck, L.b, d, r.force()});
  };
  if (end == End::exit) {
    const double exit = -rate;
    // Yade calls its routine before the drift: the drift out of contact has no call of its own.
    if (model::in_contact(L.b))
      ledger.event({double(L.steps) * s.dt, EventKind::separation, Branch::separated, d, 0.0});
    ledger.exit(exit / s.v0, exit, L.contact_time, impact, 0.5 * m * exit * exit, w);
  } else if (end == End::turn) {
    // On the code's line: damped, rest at δeq; undamped, the orbit around δeq with the pair's energy.
    const CodeLine l(s.law, r.state());
    if (s.law.gamma_n > 0.0) {
      const double tail_p = l.stored(l.eq) - l.stored(d);  // the line's work to rest; the rest is damped
      const double tail_v = ke - tail_p + f0_potential(s.law, d) - f0_potential(s.law, l.eq);
      stuck({0.0, l.stored(l.eq), f0_potential(s.law, l.eq)}, {false, NAN, NAN, l.eq}, tail_p, tail_v);
    } else {
      const double amp = std::sqrt((d - l.eq) * (d - l.eq) + m * rate * rate / l.k2);
      stuck({ke, l.stored(d), f0_potential(s.law, d)}, {true, l.eq - amp, l.eq + amp, NAN}, 0.0, 0.0);
    }
  } else if (end == End::dent) {
    stuck({}, {false, NAN, NAN, rest}, 0.0, ke);  // the dashpot takes the kinetic energy
  } else {
    stuck({ke, 0.0, f0_potential(s.law, d)}, {}, 0.0, 0.0);
  }
}

template <Code C>
model::CollisionResult run(const dem::ReplaySetup& s) {
  dem::Runner<C> r(s);
  const double m = dem::effective_mass(s);
  const Run0 k{s, m, dem::has_delta_c(C) && s.law.f0 != 0.0 ? -s.law.delta_c : 0.0, 1.0 - s.law.gamma_n * s.dt / m,
               static_cast<long>(std::ceil(s.max_periods * dem::contact_period(s, s.law.k1) / s.dt)),
               (dem::traits(C).reset_input ? s.law.conv.adhesive_reset : dem::traits(C).reset) ==
                   model::AdhesiveReset::fixed_k2,
               std::max(1L, static_cast<long>(std::ceil(5.0 * dem::contact_period(s, s.law.k1) / s.dt)))};
  // Yade and Woo have no force at t = 0: the work starts here. Yade's first kick (with the call
  // at t = 0, δ' = v0) acts over the half step before it too: from δ(0) − v0 dt.
  Loop L;
  L.t.d = r.overlap() - (dem::integrator(C) == dem::Integrator::leapfrog_force_first ? s.v0 * s.dt : 0.0);
  L.t.f = r.force();
  L.t.fh = r.f_hys();
  L.prev_rate = L.rate = r.rate();
  L.d = r.overlap();
  L.b = r.branch();
  const double u0_start = f0_potential(s.law, L.t.d);
  model::Ledger ledger(1.0, method_name(C));
  double rest = NAN;
  End end = End::exit;
  while (true) {
    advance(r, L, k);
    if (look(r, L, k, ledger, end, rest)) break;
    L.prev_rate = L.rate;
  }
  ledger.observe(L.max_d, L.max_f);
  close(r, L, k, u0_start, end, rest, ledger);
  ledger.residual(dem::plastic_overlap(s.law, r.peak()));
  model::CollisionResult out = ledger.take();
  out.solver.steps = L.steps;
  out.solver.rhs_evaluations = L.steps;
  out.solver.events = static_cast<long>(out.events.size());
  return out;
}

template <Code C>
struct Run {
  static model::CollisionResult run(const dem::ReplaySetup& s) { return luding::engine::run<C>(s); }
};
}  // namespace

model::CollisionResult replay(const dem::ReplaySetup& s) {
  dem::check_setup(s);
  return dem::dispatch<Run>(s.law.code, s);
}

dem::ReplaySetup dem_setup(const model::LawParams& p, const model::Scene& s, const DemConfig& c) {
  dem::ReplaySetup r = c.setup;
  r.law = dem::with_law(c.setup.law, p);  // f0 and δc only where the code has them
  r.v0 = s.approach_speed;
  r.dt = model::fixed_step(c.dt, c.steps_per_period, s.pair.m_eff, p.kp);
  return r;
}

model::CollisionResult collide_dem(const model::LawParams& p, const model::Scene& s, const DemConfig& c) {
  // Oblique, velocity-Verlet codes: their own loop (replay_oblique_vv.cpp); head-on as below.
  if (!s.head_on() && dem::has_oblique_vv(c.setup.law.code)) return collide_dem_oblique_vv(p, s, c);
  if (!s.head_on() && oblique_leapfrog_code(c.setup.law.code))  // Yade, Woo: replay_oblique_leapfrog.cpp
    return replay_oblique_phases(leapfrog_setup(dem_setup(p, s, c), s, c.oblique), c.phases);
  if (!s.head_on()) throw std::invalid_argument("dem replays are head-on only (impact.angle_deg = 0)");
  return replay_phases_result(dem_setup(p, s, c), c.phases);
}

double dem_unbalanced_energy(const model::CollisionResult& r) {
  const model::Energy& e = r.energy;
  return e.impact - (e.rebound + e.plastic + e.viscous + e.friction + e.left);
}

}  // namespace luding::engine
