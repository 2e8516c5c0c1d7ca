// The event loop: one monotone piece of one branch per step (docs/exact-solver.md "Events").
#include <stdexcept>
#include <string>

#include "model/damping.hpp"
#include "model/law.hpp"
#include "solver.hpp"

namespace luding::analytic::detail {

using model::Branch;
using model::EventKind;
using model::Switch;

Solver::Solver(const model::LawParams& p, const model::Scene& s, const ExactOptions& o)
    : p_(p),
      s_(s),
      o_(o),
      sc_(model::make_scaling(s.pair.m_eff, p.k1, s.normal_speed())),
      force_unit_(sc_.force_unit()),
      ratio_unit_(sc_.ratio_unit()),
      ledger_(sc_.k1 * sc_.D * sc_.D, "exact"),  // energies in m* v0² = k1 D²
      gamma_(p.gamma_n) {}

// t = 0 where the pair enters the interaction range (brief: shared conventions).
void Solver::start() {
  v_ = 1.0;
  if (model::branch_outside(p_) == Branch::non_contact) {
    b_ = Branch::non_contact;
    x_ = model::start_level(p_) / sc_.D;
    record(EventKind::enter_range);
  } else {
    b_ = Branch::loading;
    x_ = 0.0;
    touch();
    record(EventKind::contact_start);
  }
}

// γ for the whole run: constant, or eq. (11) with the Stokes number of the first touch.
void Solver::touch() {
  if (touched_) return;
  touched_ = true;
  if (p_.viscous.on) gamma_ = model::damping_at(p_, s_.pair, std::fabs(v_) * sc_.v0);
}

// One monotone piece of the current branch: its motion, the earliest armed crossing on it (a
// value), what the piece adds, and then the event, a turning point or the capture it ends in.
bool Solver::step() {
  const Motion mo(scaled(force_now()), x_, v_);
  const Zero turn = mo.next_turning();  // the monotone piece is [0, turn.t]
  const Phase end = std::isfinite(turn.t) ? mo.at(turn) : Phase{};
  const model::Guards gs = model::guards(p_, h_, b_);
  const Hit hit = earliest(gs, mo, turn, end);
  if (hit.guard < 0 && !std::isfinite(turn.t)) {
    ++pieces_;
    return close(settle(mo));
  }
  const double t_end = hit.guard >= 0 ? hit.at.t : turn.t;
  const Phase at = t_end == turn.t ? end : (hit.at.known ? hit.at.at : mo.at(t_end));
  ++pieces_;
  if (o_.record_trajectory) sample(mo, t_end);
  account(mo, t_end, at);
  t_ += t_end;
  if (hit.guard >= 0) return fire(gs.list[hit.guard], at);
  x_ = at.x;  // a turning point that ends no branch (non-contact zone, kp line, reset none)
  v_ = 0.0;
  if (const auto c = trapped_on_line()) return close(*c);
  if (const auto c = trapped_through_adhesion()) return close(*c);
  return true;
}

// The earliest crossing of the armed guards on the piece [0, turn.t]; ties: the earlier guard
// of the table wins. Counts the closed-form evaluations of every guard's search in evals_.
Solver::Hit Solver::earliest(const model::Guards& gs, const Motion& mo, const Zero& turn, const Phase& end) {
  Hit best;
  const int moving = mo.direction();
  for (int i = 0; i < gs.count; ++i) {
    const model::Guard& g = gs.list[i];
    Crossing c;
    if (g.kind == Switch::turning) {
      if (turn.direction == g.direction) c.t = turn.t;
    } else if (g.kind == Switch::force_zero) {
      // g = F_n = −m* δ'': its zeros are those of the homogeneous x'' (closed form).
      Zero z = mo.next_zero(mo.a0(), mo.j0());
      if (z.direction != -g.direction) z.t += z.period;
      if (z.t <= turn.t) c.t = z.t;
    } else {
      c = level_crossing(mo, moving, level_of(g), g.direction, turn.t, end, evals_);
    }
    if (c.t < best.at.t) best = {i, c};
  }
  return best;
}

// Every level guard is g = δ − L (model/switching.hpp); L from model::level, scaled.
double Solver::level_of(const model::Guard& g) const { return model::level(p_, h_, g.kind) / sc_.D; }

bool Solver::fire(const model::Guard& g, Phase at) {
  if (g.kind == Switch::turning)
    at.v = 0.0;
  else if (g.kind != Switch::force_zero)
    at.x = level_of(g);  // exactly on the level
  const Branch from = b_;
  h_ = model::commit(p_, h_, from, g, at.x * sc_.D);
  b_ = g.next;
  x_ = at.x;
  v_ = at.v;
  const EventKind kind = model::event_of(g, from);
  if (kind == EventKind::contact_start) touch();
  record(kind);
  if (kind == EventKind::peak) ledger_.residual(model::unloading_line(p_, h_.delta_max).delta0);
  if (b_ == Branch::separated) return exit();
  if (const auto c = trapped_on_line()) return close(*c);
  return true;
}

void Solver::record(EventKind kind) {
  if (ledger_.events() >= o_.max_events) {
    throw std::runtime_error("luding::analytic::collide: more than max_events = " + std::to_string(o_.max_events) +
                             " events (t = " + std::to_string(t_ * sc_.T) + " s) without exit or capture");
  }
  const model::LinearForce& lf = force_now();
  ledger_.event({t_ * sc_.T, kind, b_, x_ * sc_.D, lf.k * x_ * sc_.D + lf.c + lf.gamma * v_ * sc_.v0});
}

model::CollisionResult Solver::run(ExactReport& report) {
  start();
  while (step()) {
    if (pieces_ / 4 > o_.max_events + 4) {
      throw std::runtime_error("luding::analytic::collide: piece count exceeds 4 max_events = " +
                               std::to_string(4 * o_.max_events));
    }
  }
  return finish(report);
}

}  // namespace luding::analytic::detail
