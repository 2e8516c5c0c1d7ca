// The method dem:<code> (replay.hpp): the code's step (dem/runner.hpp) driven to an exit or a
// capture, with the house ledger (model/ledger.hpp) taking its events, maxima and energies.
#include "replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/law.hpp"
#include "dem/runner.hpp"
#include "model/ledger.hpp"
#include "model/time_step.hpp"

namespace luding::engine {

namespace {
using dem::Code;
using model::Branch;
using model::EventKind;

// "dem:<code>" for every code, in the order of dem::Code (the ledger keeps the pointer).
const char* method_name(Code c) {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const std::string& code : dem::code_names()) n.push_back("dem:" + code);
    return n;
  }();
  return names[static_cast<std::size_t>(c)].c_str();
}

// Potential of the conservative force besides f_hys (f_cons = dU/dδ): f0 in contact
// (liggghts-luding, aspherix) and Aspherix's ramp f0 (1 + δ/δc) on −δc < δ ≤ 0; dem::with_law
// gives the other codes f0 = δc = 0.
double f0_potential(const dem::Params& p, double d) {
  if (p.f0 == 0.0) return 0.0;
  const bool ramp = p.delta_c > 0.0;
  if (d > 0.0) return (ramp ? 0.5 * p.f0 * p.delta_c : 0.0) + p.f0 * d;
  if (!ramp || d <= -p.delta_c) return 0.0;
  return 0.5 * p.f0 * (d + p.delta_c) * (d + p.delta_c) / p.delta_c;
}

// What a replay needs besides the step: constants of the run (the hot loop keeps its state in
// locals, so that the code's Runner stays in registers: a member Runner cost +75 % instructions).
struct Run0 {
  const dem::ReplaySetup& s;
  double m, level, q;
  long limit;
  // Singh's reset with a fixed k2 (MercuryDPM, LIGGGHTS luding, Yade, Aspherix fixed_k2) moves
  // the line under a pair that reaches −kc δ: a loop through it can give energy back (with
  // k1 ≪ kp a pair that turned back inwards left later with e up to 16 in the fit of
  // cases/fit-dem-liggghts.json). For these codes a turn is a capture only when on_line proves
  // the oscillation stays off the reset; a pair still chattering through it after max_periods
  // contact periods is stuck (the one time limit kept; that capture has no rest point,
  // "rest_overlap" is null), which is what these codes do for ever in practice.
  bool singh;
};

// The trapezoidal work over the routine calls: ∫ f_hys dδ and ∫ (F − f_hys) dδ. It is the
// scheme's own kinetic-energy change (VV up to dt² (F_end² − F_0²)/8m*; leapfrog up to its ends).
struct Tally {
  double d, f, fh;  // the last routine call accounted
  double hys = 0.0, total = 0.0, half_last = 0.0;
  void add(double d1, double f1, double fh1) {
    const double dd = 0.5 * (d1 - d);
    half_last = dd;
    hys += dd * (fh1 + fh);
    total += dd * (f1 + f);
    d = d1, f = f1, fh = fh1;
  }
};

// The work up to overlap d. Leapfrog kicks with F_n over (δ_{n−1}, δ_{n+1}) / 2 each side: Yade
// has given the last call's force the half after it (its kick precedes the drift), Woo not yet
// the half before it (its kick follows the call); VV is the trapezoid itself. Less f0's potential.
template <Code C>
model::Work work(const Run0& k, const Tally& t, double d, double u0_start) {
  double half = 0.0;
  if constexpr (C == Code::yade) half = 0.5 * (d - t.d);
  if constexpr (C == Code::woo) half = -t.half_last;
  const double hys = t.hys + half * t.fh, total = t.total + half * t.f;
  return {hys, total - hys - (f0_potential(k.s.law, d) - u0_start), 0.0};
}

inline model::Event event_of(Branch from, Branch to, double t, double overlap, double force) {
  const bool was = model::in_contact(from), is = model::in_contact(to);
  EventKind k = EventKind::branch_change;
  if (!was && is) k = EventKind::contact_start;
  else if (was && !is) k = EventKind::separation;
  else if (from == Branch::loading && to == Branch::unloading) k = EventKind::peak;
  else if (from == Branch::separated && to == Branch::non_contact) k = EventKind::enter_range;
  else if (from == Branch::non_contact && to == Branch::separated) k = EventKind::leave_range;
  return {t, k, to, overlap, force};
}

// The code's line after the turn (f_hys = k2 (δ − δ0), dem::line_stiffness / plastic_overlap).
struct CodeLine {
  double k2, d0, eq;  // δeq = δ0 − f0/k2: F = 0 on the line
  inline CodeLine(const dem::Params& p, const dem::State& st)
      : k2(dem::line_stiffness(p, st)), d0(dem::plastic_overlap(p, st)), eq(d0 - p.f0 / k2) {}
  double stored(double x) const { return 0.5 * k2 * (x - d0) * (x - d0); }
};

// After a turn with Singh's reset: captured only if the oscillation about δeq cannot reach the
// line's bottom (−kc δ, where the reset starts; δ0 when kc = 0) — model::trap_on_line on the
// code's own line; the top (reloading) is dissipative. The margin is the scheme's discrete
// energy error, c = max(1e-12, (ω dt)²), as integrate/verlet.cpp widens its tolerance:
// δeq − A > bottom + c (δ0 + A), A² = (δ − δeq)² + m* δ'²/k2, without a root (no call in the loop).
inline bool on_line(const Run0& k, const dem::State& st, double d, double rate) {
  if (!st.active) return false;
  const CodeLine l(k.s.law, st);
  const double a2 = (d - l.eq) * (d - l.eq) + k.m * rate * rate / l.k2;
  const double bottom = k.s.law.kc > 0.0 ? l.k2 * l.d0 / (l.k2 + k.s.law.kc) : l.d0;
  const double c = std::fmax(1e-12, l.k2 / k.m * k.s.dt * k.s.dt);
  const double room = l.eq - bottom - c * l.d0;  // must exceed (1 + c) A
  return room > 0.0 && room * room > (1.0 + c) * (1.0 + c) * a2;
}

enum class End { exit, turn, dent, limit };

// The state of a replay's step loop between two things to look at.
struct Loop {
  Tally t;
  double max_d = 0.0, max_f = 0.0, contact_time = 0.0;  // the replay's maxima start at 0
  double prev_rate, d, rate;
  long steps = 0, touched = -1, deadline = 0;
  Branch b;
};

// Steps until something is to be looked at: a branch change, or after the first contact an
// exit, a turn, a step in the dent, the time limit. Out of line, with the loop's state in
// locals: the step's doubles stay in registers (the caller's calls would spill them).
template <Code C>
[[gnu::noinline]] void advance(dem::Runner<C>& r, Loop& io, const Run0& k) {
  Loop L = io;
  const double dt = k.s.dt;
  while (true) {
    r.step();
    ++L.steps;
    if (r.active()) L.contact_time += dt;
    L.d = r.overlap(), L.rate = r.rate();
    L.max_d = std::max(L.max_d, L.d);
    L.max_f = std::max(L.max_f, r.force());
    L.t.add(r.evaluated_at(), r.force(), r.f_hys());
    if (L.touched < 0 && L.d > 0.0) L.touched = L.steps, L.deadline = L.steps + k.limit;
    if (r.branch() != L.b) break;
    if (L.touched >= 0 && ((L.d <= k.level && L.rate < 0.0) || (L.prev_rate < 0.0 && L.rate > 0.0) ||
                           (L.b == Branch::free && L.rate < 0.0) || L.steps > L.deadline))
      break;
    L.prev_rate = L.rate;
  }
  io = L;
}

template <Code C>
model::CollisionResult run(const dem::ReplaySetup& s) {
  dem::Runner<C> r(s);
  const double m = dem::effective_mass(s);
  const Run0 k{s, m, C == Code::aspherix && s.law.f0 != 0.0 ? -s.law.delta_c : 0.0, 1.0 - s.law.gamma_n * s.dt / m,
               static_cast<long>(std::ceil(s.max_periods * dem::contact_period(s, s.law.k1) / s.dt)),
               C == Code::mercurydpm || C == Code::liggghts_luding || C == Code::yade ||
                   (C == Code::aspherix && s.law.reset == dem::Reset::fixed_k2)};
  // Yade and Woo have no force at t = 0: the work starts here. Yade's first kick (with the call
  // at t = 0, δ' = v0) acts over the half step before it too: from δ(0) − v0 dt.
  Loop L{{r.overlap() - (C == Code::yade ? s.v0 * s.dt : 0.0), r.force(), r.f_hys()}};
  L.prev_rate = L.rate = r.rate();
  L.d = r.overlap();
  L.b = r.branch();
  const double u0_start = f0_potential(s.law, L.t.d);
  model::Ledger ledger(1.0, method_name(C));
  double rest = NAN;
  End end;
  while (true) {
    advance(r, L, k);
    const double d = L.d, rate = L.rate;
    if (r.branch() != L.b) {
      const double te = double(C == Code::yade ? L.steps - 1 : L.steps) * s.dt;
      ledger.event(event_of(L.b, r.branch(), te, r.evaluated_at(), r.force()));
      L.b = r.branch();
    }
    if (L.touched >= 0) {
      if (d <= k.level && rate < 0.0) {  // apart and separating: no force again
        end = End::exit;
        break;
      }
      // Turned back inwards inside the range: no branch gives the energy back to leave.
      if (L.prev_rate < 0.0 && rate > 0.0 && (!k.singh || on_line(k, r.state(), d, rate))) {
        end = End::turn;
        break;
      }
      // The force-free dent with the dashpot alone (f_hys = 0, no f0, no clip: F = γ δ' < 0):
      // each step multiplies the drift velocity by q = 1 − γ dt/m* (VV and leapfrog alike), so
      // the pair still moves Δ q/(1 − q) after a step of Δ: it rests inside if that leaves δ > 0.
      if (L.b == Branch::free && r.f_hys() == 0.0 && s.law.f0 == 0.0 && r.force() < 0.0 && rate < 0.0 &&
          k.q > 0.0 && k.q < 1.0) {
        // The last drift: VV and Woo call the routine after it, Yade before it.
        const double last = C == Code::yade ? d - L.t.d : 2.0 * L.t.half_last;
        rest = d + last * k.q / (1.0 - k.q);
        if (rest > 1e-12 * d) {
          end = End::dent;
          break;
        }
      }
      if (L.steps > L.deadline) {
        if (!k.singh)
          throw std::runtime_error("dem replay: neither separated nor captured " + std::to_string(s.max_periods) +
                                   " contact periods after the first contact (" + std::to_string(L.steps) +
                                   " steps)");
        end = End::limit;
        break;
      }
    }
    L.prev_rate = rate;
  }
  const double d = L.d, rate = L.rate, max_d = L.max_d, max_f = L.max_f, contact_time = L.contact_time;
  const long steps = L.steps;
  const Tally& t = L.t;
  const Branch b = L.b;
  ledger.observe(max_d, max_f);
  const model::Work w = work<C>(k, t, d, u0_start);
  const double impact = 0.5 * m * s.v0 * s.v0, ke = 0.5 * m * rate * rate;
  const double te = double(C == Code::yade ? steps - 1 : steps) * s.dt;
  auto stuck = [&](const model::Kept& kept, const model::Ending& e, double tail_p, double tail_v) {
    ledger.capture(impact, {w.plastic + tail_p, w.viscous + tail_v, 0.0}, kept, e);
    ledger.event({te, EventKind::stuck, b, d, r.force()});
  };
  if (end == End::exit) {
    const double exit = -rate;
    // Yade calls its routine before the drift: the drift out of contact has no call of its own.
    if (model::in_contact(b)) ledger.event({double(steps) * s.dt, EventKind::separation, Branch::separated, d, 0.0});
    ledger.exit(exit / s.v0, exit, contact_time, impact, 0.5 * m * exit * exit, w);
  } else if (end == End::turn) {
    // On the code's line: damped, rest at δeq; undamped, the orbit around δeq with the pair's energy.
    const dem::State st = r.state();  // copies: the Runner's address never escapes (registers)
    const CodeLine l(s.law, st);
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
  const dem::State peak = r.peak();
  ledger.residual(dem::plastic_overlap(s.law, peak));
  model::CollisionResult out = ledger.take();
  out.solver.steps = steps;
  out.solver.rhs_evaluations = steps;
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

model::CollisionResult replay_phases_result(const dem::ReplaySetup& s, int phases) {
  if (phases < 1) throw std::invalid_argument("dem replay: phases must be >= 1");
  model::CollisionResult first;
  model::PhaseSpread spread{phases, 0, 0.0, 0.0};
  double total = 0.0;
  for (int k = 0; k < phases; ++k) {
    dem::ReplaySetup sk = s;
    sk.start_gap = s.start_gap + (double(k) / phases) * s.v0 * s.dt;
    model::CollisionResult r = replay(sk);
    if (k == 0) spread.min = spread.max = r.restitution;
    spread.min = std::min(spread.min, r.restitution);
    spread.max = std::max(spread.max, r.restitution);
    spread.stuck += r.stuck ? 1 : 0;
    total += r.restitution;
    if (k == 0) first = std::move(r);
  }
  first.restitution = total / phases;
  first.exit_velocity = first.restitution * s.v0;  // consistent with the (phase-averaged) restitution
  first.phases = spread;
  return first;
}

dem::ReplaySetup dem_setup(const model::LawParams& p, const model::Scene& s, const DemConfig& c) {
  dem::ReplaySetup r = c.setup;
  r.law = dem::with_law(c.setup.law, p);  // f0 and δc only where the code has them
  r.v0 = s.approach_speed;
  r.dt = model::fixed_step(c.dt, c.steps_per_period, s.pair.m_eff, p.kp);
  return r;
}

model::CollisionResult collide_dem(const model::LawParams& p, const model::Scene& s, const DemConfig& c) {
  if (!s.head_on()) throw std::invalid_argument("dem replays are head-on only (impact.angle_deg = 0)");
  return replay_phases_result(dem_setup(p, s, c), c.phases);
}

double dem_unbalanced_energy(const model::CollisionResult& r) {
  const model::Energy& e = r.energy;
  return e.impact - (e.rebound + e.plastic + e.viscous + e.friction + e.left);
}

dem::ReplayResult replay_result(const dem::ReplaySetup& s) {
  const model::CollisionResult c = replay(s);
  dem::ReplayResult r;
  r.restitution = c.restitution;
  r.stuck = c.stuck;
  r.contact_time = c.contact_time;
  r.max_overlap = c.max_overlap;
  r.max_force = c.max_force;
  r.exit_velocity = c.exit_velocity;
  r.residual_overlap = c.residual_overlap;
  r.steps = c.solver.steps;
  return r;
}

dem::PhaseSummary replay_phases(const dem::ReplaySetup& s, int phases) {
  if (phases < 1) throw std::invalid_argument("dem replay: phases must be >= 1");
  dem::PhaseSummary sum;
  double total = 0.0;
  for (int k = 0; k < phases; ++k) {  // the offsets of replay_phases_result
    dem::ReplaySetup sk = s;
    sk.start_gap = s.start_gap + (double(k) / phases) * s.v0 * s.dt;
    const dem::ReplayResult r = replay_result(sk);
    if (k == 0) {
      sum.first = r;
      sum.min = sum.max = r.restitution;
    }
    sum.min = std::min(sum.min, r.restitution);
    sum.max = std::max(sum.max, r.restitution);
    sum.stuck += r.stuck ? 1 : 0;
    total += r.restitution;
  }
  sum.mean = total / phases;
  return sum;
}

}  // namespace luding::engine
