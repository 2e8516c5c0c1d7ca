#pragma once
// The step of a DEM code's two-body replay (docs/dialects.md "Integrators"): the code's force
// routine (dialect.hpp), picked at compile time, inside its integrator — velocity Verlet
// (LIGGGHTS, Aspherix, MercuryDPM) or leapfrog (Yade, Woo) — with its dashpot velocity, its
// reported velocity and its t = 0 rule. A template on the code, so that the step loop has no
// dispatch: replay_steps (replay.cpp) and the engine's replay (engine/replay.cpp, which closes
// the house ledger) drive it.
#include <cmath>

#include "replay.hpp"
#include "routines.hpp"

namespace luding::dem {

// Two bodies on a line: body 1 left, moving right; body 2 right (or a fixed wall surface).
// Everything a step needs is copied into members (no indirection through the setup).
template <Code C>
class Runner {
 public:
  explicit Runner(const ReplaySetup& s)
      : law_(s.law), wall_(s.m2 == 0.0), m1_(s.m1), m2_(s.m2), reach_(s.r1 + (wall_ ? 0.0 : s.r2)), dt_(s.dt) {
    // Each body of a free pair moves with its momentum share (zero total momentum).
    const double share1 = wall_ ? 1.0 : s.m2 / (s.m1 + s.m2);
    v1_ = s.v0 * share1;
    v2_ = wall_ ? 0.0 : -s.v0 * (1.0 - share1);
    x1_ = s.x1;
    x2_ = s.x1 + s.r1 + (wall_ ? 0.0 : s.r2) + s.start_gap;
    // t = 0: VV codes compute forces once before the loop (MercuryDPM DPMBase.cc:4259-4274,
    // LIGGGHTS `run` setup); Yade evaluates them in its first step; Woo's first step has none.
    if constexpr (I == Integrator::velocity_verlet) evaluate();
  }
  void step() {
    if constexpr (I == Integrator::leapfrog_force_first) {  // ForceResetter → InteractionLoop (v_{n−½}) → NewtonIntegrator
      evaluate();
      kick(dt_);
      drift();
    } else if constexpr (I == Integrator::leapfrog_kick_first) {  // Leapfrog (previous forces) → Collider → ContactLoop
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
  double overlap() const { return reach_ - (x2_ - x1_); }
  double rate() const { return v1_ - v2_; }  // δ' > 0 approaching
  Kinematics kinematics() const { return {x1_, x2_, v1_, v2_, f_, st_}; }
  bool active() const { return st_.active; }
  double force() const { return f_; }                  // of the last routine call
  double f_hys() const { return fh_; }                 // its hysteretic part
  model::Branch branch() const { return b_; }          // its branch
  double evaluated_at() const { return last_; }        // its overlap (−∞ before the first)
  const State& state() const { return st_; }
  const State& peak() const { return peak_; }  // history after the last compression step

 private:
  static constexpr Integrator I = integrator(C);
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
    fh_ = r.f_hys;
    b_ = r.branch;
    if (st_.active && d > last_) peak_ = st_;  // a compression step: the history after it
    last_ = d;
  }
  Params law_;
  bool wall_;
  double m1_, m2_, reach_, dt_;
  double x1_, x2_, v1_, v2_, f_ = 0.0, fh_ = 0.0;
  model::Branch b_ = model::Branch::separated;
  double last_ = -INFINITY;  // the overlap of the last routine call
  State st_, peak_;
};

}  // namespace luding::dem
