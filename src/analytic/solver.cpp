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
    : p_(p), s_(s), o_(o) {
  sc_ = model::make_scaling(s.pair.m_eff, p.k1, s.normal_speed());
  force_unit_ = sc_.force_unit();
  ratio_unit_ = sc_.ratio_unit();
  gamma_ = p.gamma_n;
}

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

bool Solver::step() {
  hit_.t = NAN;  // hit_ belongs to this piece's motion only
  const Motion mo(scaled(force_now()), x_, v_);
  const Zero turn = mo.next_turning();  // the monotone piece is [0, turn.t]
  const Phase end = std::isfinite(turn.t) ? mo.at(turn) : Phase{};
  const model::Guards gs = model::guards(p_, h_, b_);
  const Hit hit = earliest(gs, mo, turn, end);
  if (hit.guard < 0 && !std::isfinite(turn.t)) return settle(mo);
  const double t_end = hit.guard >= 0 ? hit.t : turn.t;
  const Phase at = t_end == turn.t ? end : (t_end == hit_.t ? hit_.at : mo.at(t_end));
  account(mo, t_end, at);
  t_ += t_end;
  if (hit.guard >= 0) return fire(gs.list[hit.guard], at);
  x_ = at.x;  // a turning point that ends no branch (non-contact zone, kp line, reset none)
  v_ = 0.0;
  return !trapped_on_line() && !trapped_through_adhesion();
}

Solver::Hit Solver::earliest(const model::Guards& gs, const Motion& mo, const Zero& turn,
                             const Phase& end) const {
  Hit best;
  Evaluated best_hit;  // hit_ of the winning guard (a later guard's crossing overwrites hit_)
  for (int i = 0; i < gs.count; ++i) {
    const model::Guard& g = gs.list[i];
    double t = INFINITY;
    if (g.kind == Switch::turning) {
      if (turn.direction == g.direction) t = turn.t;
    } else if (g.kind == Switch::force_zero) {
      // g = F_n = −m* δ'': its zeros are those of the homogeneous x'' (closed form).
      Zero z = mo.next_zero(mo.a0(), mo.j0());
      if (z.direction != -g.direction) z.t += z.period;
      if (z.t <= turn.t) t = z.t;
    } else {
      t = level_time(mo, level_of(g), g.direction, turn.t, end);
    }
    if (t < best.t) {  // ties: the earlier guard of the table wins
      best = {t, i};
      best_hit = hit_;
    }
  }
  hit_ = best_hit;
  return best;
}

// Every level guard is g = δ − L (model/switching.hpp); L from model::level, scaled.
double Solver::level_of(const model::Guard& g) const { return model::level(p_, h_, g.kind) / sc_.D; }

bool Solver::fire(const model::Guard& g, Phase at) {
  if (g.kind == Switch::turning) at.v = 0.0;
  else if (g.kind != Switch::force_zero) at.x = level_of(g);  // exactly on the level
  const Branch from = b_;
  h_ = model::commit(p_, h_, from, g, at.x * sc_.D);
  b_ = g.next;
  x_ = at.x;
  v_ = at.v;
  const EventKind kind = model::event_of(g, from);
  if (kind == EventKind::contact_start) touch();
  record(kind);
  if (kind == EventKind::peak) {
    res_.residual_overlap = model::unloading_line(p_, h_.delta_max).delta0;
  }
  if (b_ == Branch::separated) {
    exit_v_ = std::fabs(v_);
    return false;
  }
  return !trapped_on_line();
}

void Solver::record(EventKind kind) {
  if (static_cast<long>(res_.events.size()) >= o_.max_events) {
    throw std::runtime_error("luding::analytic::collide: more than max_events = " +
                             std::to_string(o_.max_events) + " events (t = " +
                             std::to_string(t_ * sc_.T) + " s) without exit or capture");
  }
  const model::LinearForce& lf = force_now();
  res_.events.push_back({t_ * sc_.T, kind, b_, x_ * sc_.D, lf.k * x_ * sc_.D + lf.c + lf.gamma * v_ * sc_.v0});
}

model::CollisionResult Solver::run(ExactReport& report) {
  res_.events.reserve(8);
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
