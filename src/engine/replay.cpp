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

template <Code C>
class Replay {
 public:
  explicit Replay(const dem::ReplaySetup& s)
      : s_(s), r_(s), ledger_(1.0, method_name(C)), m_(dem::effective_mass(s)) {
    ledger_.observe(0.0, 0.0);  // the replay's maxima start at 0
    level_ = C == Code::aspherix && s.law.f0 != 0.0 ? -s.law.delta_c : 0.0;
    limit_ = static_cast<long>(std::ceil(s.max_periods * dem::contact_period(s, s.law.k1) / s.dt));
    // Yade and Woo have no force at t = 0: the work starts here. Yade's first kick (with the call
    // at t = 0, δ' = v0) acts over the half step before it too: from δ(0) − v0 dt.
    d_eval_ = r_.overlap() - (C == Code::yade ? s.v0 * s.dt : 0.0);
    f_eval_ = r_.force();
    fh_eval_ = r_.f_hys();
    u0_start_ = f0_potential(s.law, d_eval_);
    b_ = r_.branch();
  }
  model::CollisionResult run();

 private:
  void account();                      // trapezoidal work since the last routine call
  void events(Branch from);            // the branch change of this step's routine call
  bool decide(double d, double rate);  // exit or capture closes the ledger
  void capture_on_line(double d, double rate);
  bool on_line(double d, double rate) const;
  void capture(double d, const model::Kept& kept, const model::Ending& end, double tail_p, double tail_v);
  double t_eval() const { return double(C == Code::yade ? steps_ - 1 : steps_) * s_.dt; }
  model::Work work() const;

  const dem::ReplaySetup& s_;
  dem::Runner<C> r_;
  model::Ledger ledger_;
  double m_, level_ = 0.0;
  long limit_ = 0, steps_ = 0, touched_ = -1;
  double contact_time_ = 0.0;
  double d_eval_, f_eval_, fh_eval_, u0_start_;
  double w_hys_ = 0.0, w_rest_ = 0.0;  // ∫ f_hys dδ, ∫ (F − f_hys) dδ over the routine calls
  double half_last_ = 0.0;             // half the last interval between routine calls
  double prev_d_ = 0.0, prev_rate_ = 0.0;
  Branch b_;
  // Singh's reset with a fixed k2 (MercuryDPM, LIGGGHTS luding, Yade, Aspherix fixed_k2) moves the
  // line under a pair that reaches −kc δ: a loop through it can give energy back (with k1 ≪ kp a
  // pair that turned back inwards left later with e up to 16 in the fit of
  // cases/fit-dem-liggghts.json). For these codes a turn is a capture only when on_line proves
  // the oscillation stays off the reset; a pair still chattering through it after max_periods
  // contact periods is stuck (the one time limit kept; capture has no rest point, "rest_overlap"
  // is null), which is what these codes do for ever in practice.
  bool singh_ = C == Code::mercurydpm || C == Code::liggghts_luding || C == Code::yade ||
                (C == Code::aspherix && s_.law.reset == dem::Reset::fixed_k2);
};

template <Code C>
void Replay<C>::account() {
  const double d = r_.evaluated_at(), f = r_.force(), fh = r_.f_hys();
  // The trapezoid of (δ, F) over the routine calls is the scheme's own kinetic-energy change
  // (VV exactly up to dt² (F_end² − F_0²)/8m*; leapfrog up to its end terms).
  const double dd = 0.5 * (d - d_eval_);
  half_last_ = dd;
  w_hys_ += dd * (fh + fh_eval_);
  w_rest_ += dd * ((f - fh) + (f_eval_ - fh_eval_));
  d_eval_ = d;
  f_eval_ = f;
  fh_eval_ = fh;
}

// The work up to now. Leapfrog kicks with F_n over (δ_{n−1}, δ_{n+1}) / 2 each side: Yade has
// given the last call's force the half after it (its kick precedes the drift), Woo not yet the
// half before it (its kick follows the call); VV is the trapezoid itself. Less the potential of f0.
template <Code C>
model::Work Replay<C>::work() const {
  double hys = w_hys_, rest = w_rest_;
  double half = 0.0;
  if constexpr (C == Code::yade) half = 0.5 * (r_.overlap() - d_eval_);
  if constexpr (C == Code::woo) half = -half_last_;
  hys += half * fh_eval_;
  rest += half * (f_eval_ - fh_eval_);
  return {hys, rest - (f0_potential(s_.law, r_.overlap()) - u0_start_), 0.0};
}

template <Code C>
void Replay<C>::events(Branch from) {
  const Branch to = r_.branch();
  if (to == from) return;
  const bool was = model::in_contact(from), is = model::in_contact(to);
  EventKind k = EventKind::branch_change;
  if (!was && is) k = EventKind::contact_start;
  else if (was && !is) k = EventKind::separation;
  else if (from == Branch::loading && to == Branch::unloading) k = EventKind::peak;
  else if (from == Branch::separated && to == Branch::non_contact) k = EventKind::enter_range;
  else if (from == Branch::non_contact && to == Branch::separated) k = EventKind::leave_range;
  ledger_.event({t_eval(), k, to, r_.evaluated_at(), r_.force()});
}

template <Code C>
model::CollisionResult Replay<C>::run() {
  prev_d_ = r_.overlap();
  prev_rate_ = r_.rate();
  while (true) {
    r_.step();
    ++steps_;
    if (r_.active()) contact_time_ += s_.dt;
    const double d = r_.overlap(), rate = r_.rate();
    ledger_.observe(d, r_.force());
    account();
    const Branch from = b_;
    b_ = r_.branch();
    if (b_ != from) events(from);
    if (touched_ < 0 && d > 0.0) touched_ = steps_;
    if (touched_ >= 0 && decide(d, rate)) break;
    if (touched_ >= 0 && steps_ - touched_ > limit_ && singh_) {  // see Replay::singh_
      capture(d, {0.5 * m_ * rate * rate, 0.0, f0_potential(s_.law, d)}, {}, 0.0, 0.0);
      break;
    }
    if (touched_ >= 0 && steps_ - touched_ > limit_)
      throw std::runtime_error("dem replay: neither separated nor captured " + std::to_string(s_.max_periods) +
                               " contact periods after the first contact (" + std::to_string(steps_) + " steps)");
    prev_d_ = d;
    prev_rate_ = rate;
  }
  ledger_.residual(dem::plastic_overlap(s_.law, r_.peak()));
  model::CollisionResult out = ledger_.take();
  out.solver.steps = steps_;
  out.solver.rhs_evaluations = steps_;
  out.solver.events = static_cast<long>(out.events.size());
  return out;
}

template <Code C>
bool Replay<C>::decide(double d, double rate) {
  if (d <= level_ && rate < 0.0) {  // apart and separating: no force again
    const double exit = -rate;
    // Yade calls its routine before the drift: the drift out of contact has no call of its own.
    if (model::in_contact(b_)) ledger_.event({double(steps_) * s_.dt, EventKind::separation, Branch::separated, d, 0.0});
    ledger_.exit(exit / s_.v0, exit, contact_time_, 0.5 * m_ * s_.v0 * s_.v0, 0.5 * m_ * exit * exit, work());
    return true;
  }
  if (prev_rate_ < 0.0 && rate > 0.0 && (!singh_ || on_line(d, rate))) {  // turned back inwards: no way out
    capture_on_line(d, rate);
    return true;
  }
  // The force-free dent with the dashpot alone (f_hys = 0, no f0, no clip: F = γ δ' < 0): every
  // step multiplies the drift velocity by q = 1 − γ dt/m* (VV and leapfrog alike), so the pair
  // still moves Δ q/(1 − q) after a step of Δ, and rests inside if that leaves δ > 0.
  const double q = 1.0 - s_.law.gamma_n * s_.dt / m_;
  if (b_ == Branch::free && r_.f_hys() == 0.0 && s_.law.f0 == 0.0 && r_.force() < 0.0 && rate < 0.0 && q > 0.0 &&
      q < 1.0) {
    const double rest = d + (d - prev_d_) * q / (1.0 - q);
    if (rest > 1e-12 * d) {
      capture(d, {}, {false, NAN, NAN, rest}, 0.0, 0.5 * m_ * rate * rate);
      return true;
    }
  }
  return false;
}

// After a turn with Singh's reset: captured only if the oscillation about δeq cannot reach the
// line's bottom (−kc δ, where the reset starts; δ0 when kc = 0) — model::trap_on_line on the
// code's own line; the top (reloading) is dissipative. The margin is the scheme's discrete energy
// error, O((ω dt)²), as integrate/verlet.cpp widens the tolerance.
template <Code C>
bool Replay<C>::on_line(double d, double rate) const {
  const dem::State& st = r_.state();
  if (!st.active) return false;
  const double k2 = dem::line_stiffness(s_.law, st), d0 = dem::plastic_overlap(s_.law, st);
  const double eq = d0 - s_.law.f0 / k2;
  const double amp = std::sqrt((d - eq) * (d - eq) + m_ * rate * rate / k2);
  const double bottom = s_.law.kc > 0.0 ? k2 * d0 / (k2 + s_.law.kc) : d0;
  const double w_dt = std::sqrt(k2 / m_) * s_.dt;
  return eq - amp > bottom + std::fmax(1e-12, w_dt * w_dt) * (d0 + amp);
}

// The code's line (f_hys = k2 (δ − δ0), dem::line_stiffness / plastic_overlap) after the turn:
// damped, rest at δeq = δ0 − f0/k2; undamped, the orbit around δeq with the pair's energy.
template <Code C>
void Replay<C>::capture_on_line(double d, double rate) {
  const dem::State& st = r_.state();
  const double k2 = dem::line_stiffness(s_.law, st), d0 = dem::plastic_overlap(s_.law, st);
  const double eq = d0 - s_.law.f0 / k2;
  auto stored = [&](double x) { return 0.5 * k2 * (x - d0) * (x - d0); };
  const double ke = 0.5 * m_ * rate * rate;
  if (s_.law.gamma_n > 0.0) {
    const double tail_p = stored(eq) - stored(d);  // the line's work to rest; the rest is damped
    const double tail_v = ke - tail_p + f0_potential(s_.law, d) - f0_potential(s_.law, eq);
    capture(d, {0.0, stored(eq), f0_potential(s_.law, eq)}, {false, NAN, NAN, eq}, tail_p, tail_v);
    return;
  }
  const double amp = std::sqrt((d - eq) * (d - eq) + m_ * rate * rate / k2);
  capture(d, {ke, stored(d), f0_potential(s_.law, d)}, {true, eq - amp, eq + amp, NAN}, 0.0, 0.0);
}

template <Code C>
void Replay<C>::capture(double d, const model::Kept& kept, const model::Ending& end, double tail_p, double tail_v) {
  const model::Work w = work();
  ledger_.capture(0.5 * m_ * s_.v0 * s_.v0, {w.plastic + tail_p, w.viscous + tail_v, 0.0}, kept, end);
  ledger_.event({t_eval(), EventKind::stuck, b_, d, r_.force()});
}

template <Code C>
struct Run {
  static model::CollisionResult run(const dem::ReplaySetup& s) { return Replay<C>(s).run(); }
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
