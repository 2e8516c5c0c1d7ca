#pragma once
// Internal: the event loop of the exact solver (docs/exact-solver.md). One Solver per collision.
#include <cmath>

#include "collide.hpp"
#include "model/history.hpp"
#include "model/scaling.hpp"
#include "model/switching.hpp"
#include "oscillator.hpp"

namespace luding::analytic::detail {

class Solver {
 public:
  Solver(const model::LawParams& p, const model::Scene& s, const ExactOptions& o);
  model::CollisionResult run(ExactReport& report);

 private:
  struct Hit {
    double t = INFINITY;
    int guard = -1;  // index into the branch's Guards; −1: none
  };
  // solver.cpp: the branch pieces and their events.
  void start();
  bool step();
  Hit earliest(const model::Guards& gs, const Motion& mo, const Zero& turn, const Phase& end) const;
  // crossing.cpp: level crossings on a monotone piece.
  double level_time(const Motion& mo, double level, int dir, double tau, const Phase& end) const;
  double final_crossing(const Motion& mo, double level, int dir, double s0) const;
  double crossing(const Motion& mo, double level, int dir, double s0, double t1, double s1,
                  double start = NAN) const;
  void carry_hit(const Motion& mo, double t, double accel) const;
  double undamped_crossing(const Motion& mo, double level, int dir, double tau) const;
  Phase tanh_crossing(const Motion& mo, double d, double y, double ve) const;
  double first_guess(const Motion& mo, double level, int dir, double t1, double s1) const;
  double level_of(const model::Guard& g) const;
  bool fire(const model::Guard& g, Phase at);
  void touch();
  void record(model::EventKind kind);
  // capture.cpp: capture decided by model::trap_on_line / trap_through_adhesion, or by the
  // closed form settling.
  bool trapped_on_line();
  bool trapped_through_adhesion();
  bool settle(const Motion& mo);
  void tail(const Motion& mo, double x_end);
  void finish_capture(double x_end, double v_end, double stored);
  double stored_energy(double x_end) const;
  // accounting.cpp: what every piece adds to the result (exact per piece).
  void account(const Motion& mo, double t_end, const Phase& end);
  void clipped_work(double x0, double x1);
  void sample(const Motion& mo, double t_end);
  Oscillator scaled(const model::LinearForce& lf) const;
  double hysteretic_offset(const model::LinearForce& lf) const;
  double force_si(model::Branch b, double x, double v) const;
  const model::LinearForce& force_now();
  double conservative_potential(double x) const;
  model::CollisionResult finish(ExactReport& report);

  const model::LawParams& p_;
  const model::Scene& s_;
  const ExactOptions& o_;
  model::Scaling sc_;  // model/scaling.hpp; every tolerance below is relative to it
  double force_unit_ = 0.0, ratio_unit_ = 0.0;  // sc_.force_unit(), sc_.ratio_unit(): once per run
  double gamma_ = 0.0;  // SI damping, frozen at first touch
  bool touched_ = false;
  model::Branch b_ = model::Branch::separated;
  model::History h_;
  model::LinearForce lf_;  // force law of the current branch b_ (force_now())
  struct ForceKey {
    model::Branch b = model::Branch::separated;
    double delta_max = NAN, gamma = NAN;  // NaN: lf_ not computed yet
  } lf_key_;
  double x_ = 0.0, v_ = 0.0, t_ = 0.0;  // scaled state and time
  // Scaled accumulators.
  double contact_ = 0.0, plastic_ = 0.0, viscous_ = 0.0, left_ = 0.0;
  double max_x_ = -INFINITY, max_f_ = -INFINITY, exit_v_ = 0.0;
  long pieces_ = 0;
  mutable long evals_ = 0;
  struct Evaluated {
    double t = NAN;
    Phase at;
  };
  mutable Evaluated hit_;  // the last point evaluated by crossing(): reused as the event state
  model::CollisionResult res_;
};

}  // namespace luding::analytic::detail
