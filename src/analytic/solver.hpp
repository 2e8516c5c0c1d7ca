#pragma once
// Internal: the event loop of the exact solver (docs/exact-solver.md). One Solver per collision.
// The run's state between pieces (where the motion is, on which branch, with which history) and
// its tally are the only members; a piece, its crossing, its event and a capture are values that
// one function returns and the loop commits (step, close).
#include <cmath>
#include <optional>

#include "collide.hpp"
#include "crossing.hpp"
#include "model/history.hpp"
#include "model/ledger.hpp"
#include "model/scaling.hpp"
#include "model/switching.hpp"
#include "oscillator.hpp"

namespace luding::analytic::detail {

// The larger of a running maximum a and a value b; a NaN b is ignored, as by std::fmax (which
// GCC calls out of line, ~10 instructions, without -ffinite-math-only; a is never NaN here).
inline double larger(double a, double b) { return b > a ? b : a; }

// What the run's pieces, or a capture's infinite tail, add (scaled): time in contact,
// hysteretic and viscous work, and the largest overlap and force reached.
struct Tally {
  double contact = 0.0, plastic = 0.0, viscous = 0.0;
  double max_x = -INFINITY, max_f = -INFINITY;
  void add(const Tally& t) {
    contact += t.contact;
    plastic += t.plastic;
    viscous += t.viscous;
    max_x = larger(max_x, t.max_x);
    max_f = larger(max_f, t.max_f);
  }
};

// A capture decision (capture.cpp): what the infinite tail still adds, what the pair keeps and
// where it ends; `delta_max` the history the rest point commits (settling on the loading line).
struct Captured {
  Tally tail;
  model::Kept kept;      // scaled
  model::Ending ending;  // SI
  double delta_max = NAN;
};

class Solver {
 public:
  Solver(const model::LawParams& p, const model::Scene& s, const ExactOptions& o);
  model::CollisionResult run(ExactReport& report);

 private:
  struct Hit {
    int guard = -1;  // index into the branch's Guards; −1: none
    Crossing at;     // the guard's crossing (at.t = INFINITY: none)
  };
  // solver.cpp: the branch pieces and their events.
  void start();
  bool step();
  Hit earliest(const model::Guards& gs, const Motion& mo, const Zero& turn, const Phase& end);
  double level_of(const model::Guard& g) const;
  bool fire(const model::Guard& g, Phase at);
  void touch();
  void record(model::EventKind kind);
  // capture.cpp: capture decided by model::trap_on_line / trap_through_adhesion, or by the
  // closed form settling; each returns the capture, close() commits it.
  std::optional<Captured> trapped_on_line() const;
  std::optional<Captured> trapped_through_adhesion() const;
  Captured settle(const Motion& mo) const;
  Tally tail(const Motion& mo, double x_end) const;
  model::Kept kept(double x_end, double v_end, double stored) const;
  double stored_energy(double x_end, const model::History& h) const;
  bool close(const Captured& c);
  // accounting.cpp: what every piece adds to the result (exact per piece).
  void account(const Motion& mo, double t_end, const Phase& end);
  double clipped_work(double x0, double x1) const;
  void sample(const Motion& mo, double t_end);
  Oscillator scaled(const model::LinearForce& lf) const;
  double hysteretic_offset(const model::LinearForce& lf) const;
  double force_si(model::Branch b, double x, double v) const;
  const model::LinearForce& force_now();
  double conservative_potential(double x) const;
  bool exit();
  model::CollisionResult finish(ExactReport& report);

  const model::LawParams& p_;
  const model::Scene& s_;
  const ExactOptions& o_;
  model::Scaling sc_;                           // model/scaling.hpp; every tolerance below is relative to it
  double force_unit_ = 0.0, ratio_unit_ = 0.0;  // sc_.force_unit(), sc_.ratio_unit(): once per run
  model::Ledger ledger_;                        // events, maxima, the closing energy balance (model/ledger.hpp)
  double gamma_ = 0.0;                          // SI damping, frozen at first touch
  bool touched_ = false;
  // The run's state between pieces.
  model::Branch b_ = model::Branch::separated;
  model::History h_;
  double x_ = 0.0, v_ = 0.0, t_ = 0.0;  // scaled state and time
  // The force law of b_ (force_now()), recomputed only when its key changes.
  model::LinearForce lf_;
  struct ForceKey {
    model::Branch b = model::Branch::separated;
    double delta_max = NAN, gamma = NAN;  // NaN: lf_ not computed yet
  } lf_key_;
  // Scaled accumulators.
  Tally tally_;
  long pieces_ = 0, evals_ = 0;
};

}  // namespace luding::analytic::detail
