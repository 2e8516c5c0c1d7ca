#include "replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "model/time_step.hpp"
#include "routines.hpp"

namespace luding::dem {

namespace {
constexpr double kMaxSteps = 1e9;  // hard bound on one replay (a step is a few ns)

// The code's routine, picked at compile time so that the step loop has no dispatch (the
// switch of contact_force runs once per replay, in dispatch()).
template <Code C>
Force routine(const Params& p, const State& s, double delta, double delta_dot) {
  if constexpr (C == Code::mercurydpm)
    return detail::mercury(p, s, delta, delta_dot);
  else if constexpr (C == Code::liggghts_luding)
    return detail::liggghts_luding(p, s, delta, delta_dot);
  else if constexpr (C == Code::liggghts_hysteresis)
    return detail::liggghts_hysteresis(p, s, delta, delta_dot);
  else if constexpr (C == Code::liggghts_hysteresis_304)
    return detail::liggghts_304(p, s, delta, delta_dot);
  else if constexpr (C == Code::aspherix)
    return detail::aspherix(p, s, delta, delta_dot);
  else if constexpr (C == Code::yade)
    return detail::yade(p, s, delta, delta_dot);
  else
    return detail::woo(p, s, delta, delta_dot);
}

// Two bodies on a line: body 1 left, moving right; body 2 right (or a fixed wall surface).
// Everything a step needs is copied into members (no indirection through the setup).
template <Code C>
class Runner {
 public:
  explicit Runner(const ReplaySetup& s);
  void step();
  double overlap() const { return reach_ - (x2_ - x1_); }
  double rate() const { return v1_ - v2_; }  // δ' > 0 approaching
  Kinematics kinematics() const { return {x1_, x2_, v1_, v2_, f_, st_}; }
  bool active() const { return st_.active; }
  double force() const { return f_; }
  const State& state() const { return st_; }
  const State& peak() const { return peak_; }  // history after the last compression step

 private:
  void kick(double h) {  // F > 0 pushes the bodies apart (divisions kept: same round-off as before)
    v1_ -= h * f_ / m1_;
    if (!wall_) v2_ += h * f_ / m2_;
  }
  void drift() {
    x1_ += dt_ * v1_;
    if (!wall_) x2_ += dt_ * v2_;
  }
  void evaluate() {
    const double d = overlap();
    const Force r = routine<C>(law_, st_, d, rate());
    st_ = r.next;  // the per-step history commit of every code
    f_ = r.force;
    if (st_.active && d > last_) peak_ = st_;  // a compression step: the history after it
    last_ = d;
  }
  Params law_;
  bool wall_;
  double m1_, m2_, reach_, dt_;
  double x1_, x2_, v1_, v2_, f_ = 0.0;
  double last_ = -INFINITY;  // the overlap of the last routine call
  State st_, peak_;
};

template <Code C>
Runner<C>::Runner(const ReplaySetup& s)
    : law_(s.law), wall_(s.m2 == 0.0), m1_(s.m1), m2_(s.m2), reach_(s.r1 + (wall_ ? 0.0 : s.r2)), dt_(s.dt) {
  // Each body of a free pair moves with its momentum share (zero total momentum).
  const double share1 = wall_ ? 1.0 : s.m2 / (s.m1 + s.m2);
  v1_ = s.v0 * share1;
  v2_ = wall_ ? 0.0 : -s.v0 * (1.0 - share1);
  x1_ = s.x1;
  x2_ = s.x1 + s.r1 + (wall_ ? 0.0 : s.r2) + s.start_gap;
  // t = 0: VV codes compute forces once before the loop (MercuryDPM DPMBase.cc:4259-4274,
  // LIGGGHTS `run` setup); Yade evaluates them in its first step; Woo's first step has none.
  if constexpr (C != Code::yade && C != Code::woo) evaluate();
}

template <Code C>
void Runner<C>::step() {
  if constexpr (C == Code::yade) {  // ForceResetter → InteractionLoop (v_{n−½}) → NewtonIntegrator
    evaluate();
    kick(dt_);
    drift();
  } else if constexpr (C == Code::woo) {  // Leapfrog (previous forces) → Collider → ContactLoop
    kick(dt_);
    drift();
    evaluate();
  } else {  // fix nve/sphere: v += F dt/2m, x += v dt, F(x, v_{n+½}), v += F dt/2m
    kick(0.5 * dt_);
    drift();
    evaluate();
    kick(0.5 * dt_);
  }
}

void check(const ReplaySetup& s) {
  const bool ok = s.law.k1 > 0.0 && s.law.kp > s.law.k1 && s.m1 > 0.0 && s.m2 >= 0.0 && s.r1 > 0.0 && s.v0 > 0.0 &&
                  s.dt > 0.0 && std::isfinite(s.dt) && s.start_gap >= 0.0;
  if (!ok) throw std::invalid_argument("dem replay: needs k1 > 0, kp > k1, masses > 0, v0 > 0, dt > 0, start_gap >= 0");
  const double approach = s.start_gap / (s.v0 * s.dt);
  const double contact = s.stuck_periods * contact_period(s, s.law.k1) / s.dt;
  if (!(approach + contact < kMaxSteps)) {
    char n[32];
    std::snprintf(n, sizeof n, "%.3g", approach + contact);  // a short count (never 300 digits or -nan)
    throw std::invalid_argument(std::string("dem replay: ") + (n[0] == '-' && n[1] == 'n' ? n + 1 : n) +
                                " steps needed (start_gap/(v0 dt) + 100 t_c/dt) exceeds 1e9; raise dt");
  }
}
}  // namespace

double effective_mass(const ReplaySetup& s) { return s.m2 == 0.0 ? s.m1 : s.m1 * s.m2 / (s.m1 + s.m2); }

double contact_period(const ReplaySetup& s, double k) { return model::contact_period(effective_mass(s), k); }

namespace {
template <Code C>
Kinematics steps_of(const ReplaySetup& s, long n) {
  Runner<C> r(s);
  for (long i = 0; i < n; ++i) r.step();
  return r.kinematics();
}

template <Code C>
ReplayResult replay_of(const ReplaySetup& s) {
  Runner<C> r(s);
  ReplayResult out;
  const double level = C == Code::aspherix && s.law.f0 != 0.0 ? -s.law.delta_c : 0.0;
  const long stuck_steps = static_cast<long>(std::ceil(s.stuck_periods * contact_period(s, s.law.k1) / s.dt));
  long touched = -1;
  while (true) {
    r.step();
    ++out.steps;
    if (r.active()) out.contact_time += s.dt;
    const double d = r.overlap();
    out.max_overlap = std::max(out.max_overlap, d);
    out.max_force = std::max(out.max_force, r.force());
    if (touched < 0 && d > 0.0) touched = out.steps;
    if (touched >= 0 && d <= level && r.rate() < 0.0) break;  // apart and separating: no force again
    if (touched >= 0 && out.steps - touched > stuck_steps) {
      out.stuck = true;
      break;
    }
  }
  out.end = r.kinematics();
  out.residual_overlap = plastic_overlap(s.law, r.peak());
  if (!out.stuck) {
    out.exit_velocity = -r.rate();
    out.restitution = out.exit_velocity / s.v0;
  }
  return out;
}

// The one switch on the code per replay.
template <template <Code> class F, class... A>
auto dispatch(Code c, A&&... a) {
  switch (c) {
    case Code::mercurydpm: return F<Code::mercurydpm>::run(a...);
    case Code::liggghts_luding: return F<Code::liggghts_luding>::run(a...);
    case Code::liggghts_hysteresis: return F<Code::liggghts_hysteresis>::run(a...);
    case Code::liggghts_hysteresis_304: return F<Code::liggghts_hysteresis_304>::run(a...);
    case Code::aspherix: return F<Code::aspherix>::run(a...);
    case Code::yade: return F<Code::yade>::run(a...);
    case Code::woo: break;
  }
  return F<Code::woo>::run(a...);
}

template <Code C>
struct Steps {
  static Kinematics run(const ReplaySetup& s, long n) { return steps_of<C>(s, n); }
};
template <Code C>
struct Replay {
  static ReplayResult run(const ReplaySetup& s) { return replay_of<C>(s); }
};
}  // namespace

Kinematics replay_steps(const ReplaySetup& s, long n) {
  check(s);
  return dispatch<Steps>(s.law.code, s, n);
}

ReplayResult replay(const ReplaySetup& s) {
  check(s);
  return dispatch<Replay>(s.law.code, s);
}

PhaseSummary replay_phases(const ReplaySetup& s, int phases) {
  if (phases < 1) throw std::invalid_argument("dem replay: phases must be >= 1");
  PhaseSummary sum;
  double total = 0.0;
  for (int k = 0; k < phases; ++k) {
    ReplaySetup sk = s;
    sk.start_gap = s.start_gap + (double(k) / phases) * s.v0 * s.dt;
    const ReplayResult r = replay(sk);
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

}  // namespace luding::dem
