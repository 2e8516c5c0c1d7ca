#include "replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace luding::dem {

namespace {
constexpr double kMaxSteps = 1e9;  // hard bound on one replay (a step is a few ns)

// Two bodies on a line: body 1 left, moving right; body 2 right (or a fixed wall surface).
class Runner {
 public:
  explicit Runner(const ReplaySetup& s);
  void step();
  double overlap() const { return s_.r1 + (wall() ? 0.0 : s_.r2) - (x2_ - x1_); }
  double rate() const { return v1_ - v2_; }  // δ' > 0 approaching
  Kinematics kinematics() const { return {x1_, x2_, v1_, v2_, f_, st_}; }
  bool active() const { return st_.active; }
  double force() const { return f_; }

 private:
  bool wall() const { return s_.m2 == 0.0; }
  void kick(double h) {  // F > 0 pushes the bodies apart
    v1_ -= h * f_ / s_.m1;
    if (!wall()) v2_ += h * f_ / s_.m2;
  }
  void drift() {
    x1_ += s_.dt * v1_;
    if (!wall()) x2_ += s_.dt * v2_;
  }
  void evaluate() {
    const Force r = contact_force(s_.law, st_, overlap(), rate());
    st_ = r.next;  // the per-step history commit of every code
    f_ = r.force;
  }
  const ReplaySetup& s_;
  double x1_, x2_, v1_, v2_, f_ = 0.0;
  State st_;
};

Runner::Runner(const ReplaySetup& s) : s_(s) {
  // Each body of a free pair moves with its momentum share (zero total momentum).
  const double share1 = wall() ? 1.0 : s.m2 / (s.m1 + s.m2);
  v1_ = s.v0 * share1;
  v2_ = wall() ? 0.0 : -s.v0 * (1.0 - share1);
  x1_ = s.x1;
  x2_ = s.x1 + s.r1 + (wall() ? 0.0 : s.r2) + s.start_gap;
  // t = 0: VV codes compute forces once before the loop (MercuryDPM DPMBase.cc:4259-4274,
  // LIGGGHTS `run` setup); Yade evaluates them in its first step; Woo's first step has none.
  if (velocity_verlet(s.law.code)) evaluate();
}

void Runner::step() {
  switch (s_.law.code) {
    case Code::yade:  // ForceResetter → InteractionLoop (v_{n−½}) → NewtonIntegrator
      evaluate();
      kick(s_.dt);
      drift();
      return;
    case Code::woo:  // Leapfrog (previous forces) → Collider → ContactLoop
      kick(s_.dt);
      drift();
      evaluate();
      return;
    default:  // fix nve/sphere: v += F dt/2m, x += v dt, F(x, v_{n+½}), v += F dt/2m
      kick(0.5 * s_.dt);
      drift();
      evaluate();
      kick(0.5 * s_.dt);
  }
}

void check(const ReplaySetup& s) {
  const bool ok = s.law.k1 > 0.0 && s.law.kp > s.law.k1 && s.m1 > 0.0 && s.m2 >= 0.0 && s.r1 > 0.0 &&
                  s.v0 > 0.0 && s.dt > 0.0 && std::isfinite(s.dt) && s.start_gap >= 0.0;
  if (!ok) throw std::invalid_argument("dem replay: needs k1 > 0, kp > k1, masses > 0, v0 > 0, dt > 0, start_gap >= 0");
  const double approach = s.start_gap / (s.v0 * s.dt);
  const double contact = s.stuck_periods * contact_period(s, s.law.k1) / s.dt;
  if (!(approach + contact < kMaxSteps))
    throw std::invalid_argument("dem replay: " + std::to_string(approach + contact) +
                                " steps needed (start_gap/(v0 dt) + 100 t_c/dt) exceeds 1e9; raise dt");
}
}  // namespace

double effective_mass(const ReplaySetup& s) { return s.m2 == 0.0 ? s.m1 : s.m1 * s.m2 / (s.m1 + s.m2); }

double contact_period(const ReplaySetup& s, double k) { return M_PI * std::sqrt(effective_mass(s) / k); }

Kinematics replay_steps(const ReplaySetup& s, long n) {
  check(s);
  Runner r(s);
  for (long i = 0; i < n; ++i) r.step();
  return r.kinematics();
}

ReplayResult replay(const ReplaySetup& s) {
  check(s);
  Runner r(s);
  ReplayResult out;
  const double level = s.law.code == Code::aspherix && s.law.f0 != 0.0 ? -s.law.delta_c : 0.0;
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
  if (!out.stuck) {
    out.exit_velocity = -r.rate();
    out.restitution = out.exit_velocity / s.v0;
  }
  return out;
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
