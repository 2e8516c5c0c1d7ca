// What happens at an event of the GSL loop: history commit and branch switch (the switching
// table of model/switching.hpp), tangential mode switches, and the capture decisions.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "loop.hpp"
#include "model/trap.hpp"

namespace luding::integrate::detail {

namespace {
// A chattering contact that keeps switching without end is a real error, not a result.
constexpr long kMaxEvents = 1000000;
}  // namespace

// An f0 well re-captures the pair after every separation; each re-contact (through δ = 0 from
// the non-contact range, where ½ δ'² is the energy above the contact level) loses the work of
// one contact. When that loss is so small that, at the rate of the last re-contact, exhausting
// the energy left above the contact level takes more switches than kMaxEvents, the run is
// refused now instead of after the limit's ~10 s of integration (an undamped elastic core losing
// only W(δ*) per bounce needs ~1e9). The losses shrink with the energy (the peaks drop), so the
// count is rather under- than over-estimated; the exact solver refuses such runs at its own
// max_events. Decided after a few re-contacts, once the loss per re-contact is established.
void EventLoop::check_chattering() {
  constexpr long kSettled = 16;
  const double e = 0.5 * y_[V] * y_[V];
  const double loss = contact_energy_ - e;
  contact_energy_ = e;
  if (recontacts_++ == 0) events_at_contact_ = events_;
  if (recontacts_ <= kSettled) return;
  const double per_contact = double(events_ - events_at_contact_) / double(recontacts_ - 1);
  const double remaining = loss > 0.0 ? e / loss : INFINITY;  // re-contacts still to come
  if (!(double(events_) + remaining * per_contact > double(kMaxEvents))) return;
  char what[320];
  std::snprintf(what, sizeof what,
                "collide_gsl: chattering capture in the f0 well needs more than the limit of %ld "
                "switches per collision: after %ld re-contacts each loses %.3g of the energy left "
                "above the contact level (%.3g switches per re-contact, ~%.3g to come)",
                kMaxEvents, recontacts_, loss > 0.0 ? loss / e : 0.0, per_contact, remaining * per_contact);
  throw std::runtime_error(what);
}

void EventLoop::record_event(double t, model::EventKind k) {
  rec_.event(t * sc_.T, k, branch_, y_[X] * sc_.D, force_si(y_));
  sample_now(t);
}

void EventLoop::sample_now(double t) {
  const double x = y_[X], v = y_[V];
  if (ctx_.oblique && o_.record_trajectory) {
    rec_.sample(t * sc_.T, x * sc_.D, v * sc_.v0, force_si(y_), branch_, tangential_sample(x, v, y_[U], y_[XI]));
  } else {
    rec_.sample(t * sc_.T, x * sc_.D, v * sc_.v0, force_si(y_), branch_);
  }
}

// SI tangential state at scaled (x, v, u, ξ) in the current mode: ξ on the cone while sliding,
// no spring out of contact (a new contact starts relaxed, tangential.cpp decide_mode).
model::TangentialSample EventLoop::tangential_sample(double x, double v, double u, double xi) const {
  const TangentialModel& tm = ctx_.tm;
  const BranchForce& bf = ctx_.bf;
  if (ctx_.ts.mode == TMode::slip) xi = slaved_spring(tm, bf, ctx_.ts.s, x, v, u);
  if (ctx_.ts.mode == TMode::off) xi = 0.0;
  const double f = tangential_force(tm, ctx_.ts, bf, x, v, u, xi);
  return {xi * sc_.D, u * sc_.v0, f * sc_.force_unit()};
}

void EventLoop::apply(const Armed& a, double t, State y) {
  if (++events_ > kMaxEvents)
    throw std::runtime_error("collide_gsl: more than " + std::to_string(kMaxEvents) +
                             " switches in one collision (chattering contact?)");
  if (a.tangential) {
    apply_tangential(a.tang, t, y);
  } else if (a.silent) {
    y[V] = 0.0;
    if (ctx_.bf.undamped()) project_energy(true, y);
    wp_entry_ = plastic_at(y);
    y[WV] = viscous_at(y);
    t_ = t;
    y_ = y;
    configure(false);
  } else {
    apply_normal(a.normal, t, y);
  }
}

void EventLoop::apply_tangential(const TGuard& g, double t, State y) {
  const TMode before = ctx_.ts.mode;
  wp_entry_ = plastic_at(y);
  y[WV] = viscous_at(y);
  t_ = t;
  y_ = y;
  switch (g.kind) {
    case TSwitch::slip_end: {  // the stick force stays inside: ξ continues from the cone
      y_[XI] = slaved_spring(ctx_.tm, ctx_.bf, ctx_.ts.s, y_[X], y_[V], y_[U]);
      const int ended = ctx_.ts.s;
      ctx_.ts = decide_mode(ctx_.tm, ctx_.bf, {TMode::stick, 0, 0}, y_.data(), ended);
      break;
    }
    case TSwitch::coulomb_zero:  // F_C = 0: d|A|/dt flips sign, decide afresh on the other side
      ctx_.ts.a_side = g.direction;
      ctx_.ts = decide_mode(ctx_.tm, ctx_.bf, ctx_.ts, y_.data());
      break;
    case TSwitch::stick_plus:
    case TSwitch::stick_minus: {
      // The stick force reached the cone (on it by construction, whatever the round-off of a
      // nearly vanishing F_C): it slides if it keeps leaving the cone.
      const int side = g.kind == TSwitch::stick_plus ? +1 : -1;
      if (slip_persistence(ctx_.tm, ctx_.bf, side, y_[X], y_[V], y_[U]) > 0.0 || leaves_cone(g))
        ctx_.ts = {TMode::slip, side, 0};
      break;
    }
  }
  configure(false);
  record_mode_change(before);
}

// A stick ↔ slip change of the tangential mode is an event of its own (oblique impacts); so is
// the mode a contact starts in.
void EventLoop::record_mode_change(TMode before, bool always) {
  if (!ctx_.oblique || (ctx_.ts.mode == before && !always) || !model::in_contact(branch_)) return;
  record_event(t_, ctx_.ts.mode == TMode::slip ? model::EventKind::slip : model::EventKind::stick);
}

// Grazing contact with the cone (S ≈ 0 where the stick force reaches it): the first-order test
// of decide_mode is blind, so look an instant ahead along the stick motion.
bool EventLoop::leaves_cone(const TGuard& g) {
  double f[kMaxDim];
  ctx_.rhs(y_.data(), f);
  State ahead = y_;
  const double eps = 1e-7 * (cap_ < 1.0 ? cap_ : 1.0);
  for (int i = 0; i < ctx_.dim(); ++i) ahead[i] += eps * f[i];
  return tangential_switch_value(ctx_.tm, ctx_.bf, ctx_.ts, g.kind, ahead.data()) > 0.0;
}

void EventLoop::apply_normal(const model::Guard& g, double t, State y) {
  const model::Branch from = branch_;
  // Put the state exactly on the switching surface: δ' = 0 for turning points, the level for
  // the level switches (all of the form g = δ − level, model/switching.hpp).
  if (g.kind == model::Switch::turning) {
    y[V] = 0.0;
  } else if (g.kind != model::Switch::force_zero) {
    const double d = y[X] * sc_.D;
    y[X] = (d - env().value_xv(g, y[X], y[V])) / sc_.D;
  }
  if (ctx_.bf.undamped()) project_energy(g.kind == model::Switch::turning, y);
  wp_entry_ = plastic_at(y);  // W_p at the event, the next branch's entry value
  y[WV] = viscous_at(y);
  hist_ = model::commit(p_, hist_, from, g, y[X] * sc_.D);
  branch_ = g.next;
  t_ = t;
  y_ = y;
  const TMode mode_before = ctx_.ts.mode;
  const model::EventKind kind = model::event_of(g, from);
  if (kind == model::EventKind::contact_start && !touched_) freeze_damping();
  if (kind == model::EventKind::contact_start && from == model::Branch::non_contact) check_chattering();
  configure(true);
  if (kind == model::EventKind::peak) rec_.peak(hist_);
  record_event(t_, kind);
  record_mode_change(mode_before, kind == model::EventKind::contact_start);
  if (branch_ == model::Branch::separated) finish_exit(t_);
}

// Capture decisions at a branch entry (and at turning points, which enter the same line):
// trap_on_line on un/reloading lines, the creep of an overdamped branch, the damped dent.
bool EventLoop::entry_decides() {
  if ((branch_ == model::Branch::unloading || branch_ == model::Branch::plastic_limit) && try_trap(t_)) return true;
  if (try_settle(t_)) return true;
  if (y_[V] == 0.0 && (branch_ == model::Branch::adhesive || branch_ == model::Branch::free)) {
    const model::Trap a = model::trap_through_adhesion(p_, hist_, y_[X] * sc_.D, gamma_si(0.0), kTrapRelTol);
    if (a.trapped) {  // a turn below the line with reset none (the only turning point there)
      Capture c;
      c.through_adhesion = true;
      c.orbit = !std::isfinite(a.rest);
      c.low = y_[X] * sc_.D;
      c.high = a.high;
      c.rest = a.rest;
      finish_stuck(t_, c);
      return true;
    }
  }
  if (branch_ != model::Branch::free || p_.f0 != 0.0 || model::clipping(p_)) return false;
  // Force-free dent (kc = 0): only damping acts; it stops the pair inside if the coasting
  // distance does not reach δ = 0 (numerics.md "viscous sticking").
  const double delta = y_[X] * sc_.D;
  const double dist = dent_stopping_distance(p_, s_.pair, std::fabs(y_[V]) * sc_.v0, gamma_si(y_[V]));
  if (!(dist <= delta * (1.0 + kTrapRelTol))) return false;  // stops before δ = 0
  Capture c;
  c.rest = std::max(delta - dist, 0.0);
  finish_stuck(t_, c);
  return true;
}

// A level guard that starts on its level (within rounding) while the motion moves through it in
// its direction ends the branch at once: a branch of zero width in the direction of motion, e.g.
// the dent or the adhesive branch of a line elastic to round-off (δ0 = δmin = 0) entered at δ = 0
// on the way out. The first-crossing test of a step (pre-side at the start) never sees it. Same
// decision and tolerance as the exact solver (analytic/solver.cpp level_time): the motion's
// direction is that of δ', or of δ'' when δ' = 0; the first guard of the table wins a tie.
bool EventLoop::passes_through() {
  const double acc = -ctx_.bf.force(y_[X], y_[V]);
  const int dir = y_[V] != 0.0 ? (y_[V] > 0.0 ? 1 : -1) : (acc > 0.0 ? 1 : (acc < 0.0 ? -1 : 0));
  if (dir == 0) return false;
  const double delta = y_[X] * sc_.D;
  for (const Armed& a : armed_) {
    if (a.tangential || a.silent || a.normal.direction != dir) continue;
    if (!model::is_level(a.normal.kind)) continue;
    const double g = env().value(a, y_.data());
    if (!(dir * g >= 0.0 && dir * g <= model::level_tolerance(delta - g, delta))) continue;
    apply(a, t_, y_);
    return true;
  }
  return false;
}

bool EventLoop::try_trap(double t) {
  const model::Trap tr = model::trap_on_line(p_, hist_, branch_, y_[X] * sc_.D, y_[V] * sc_.v0, s_.pair.m_eff,
                                             gamma_si(y_[V]), kTrapRelTol);
  if (!tr.trapped) return false;
  Capture c;
  c.orbit = !std::isfinite(tr.rest);
  c.low = tr.low;
  c.high = tr.high;
  c.rest = tr.rest;
  if (!c.orbit) observe_to_turn();
  finish_stuck(t, c);
  return true;
}

// Over- or critically damped branches that creep to rest (outcome.hpp creep_rest).
bool EventLoop::try_settle(double t) {
  const double eq = creep_rest(p_, hist_, branch_, s_.pair.m_eff, gamma_si(y_[V]), y_[X] * sc_.D, y_[V] * sc_.v0);
  if (!std::isfinite(eq)) return false;
  settle_at(t, eq);
  return true;
}

void EventLoop::settle_at(double t, double rest) {
  Capture c;
  c.rest = rest;
  if (branch_ == model::Branch::loading) {  // δmax → δeq: the line of the rest point
    hist_.delta_max = rest;
    rec_.peak(hist_);
  }
  finish_stuck(t, c);
}

// A damped branch (k > 0) whose motion has died out to its equilibrium within the trap tolerance
// is at rest there, even if the next turning point of the closed form is still far (a barely
// under-damped creep, e.g. γ(|δ'|) → 2 √(m* k1) with the equilibrium on the dent's edge).
bool EventLoop::try_converged(double t) {
  const double eq = converged_rest(p_, hist_, branch_, s_.pair.m_eff, gamma_si(y_[V]), y_[X] * sc_.D, y_[V] * sc_.v0,
                                   rest_tolerance(o_.rel_tol));
  if (!std::isfinite(eq)) return false;
  if (branch_ != model::Branch::loading) return try_trap(t);
  settle_at(t, eq);
  return true;
}

void EventLoop::finish_stuck(double t, Capture c) {
  c.branch = branch_;
  c.h = hist_;
  c.delta = y_[X] * sc_.D;
  c.rate = y_[V] * sc_.v0;
  c.force = force_si(y_);
  if (ctx_.oblique) {
    const double xi =
        ctx_.ts.mode == TMode::slip ? slaved_spring(ctx_.tm, ctx_.bf, ctx_.ts.s, y_[X], y_[V], y_[U]) : y_[XI];
    const double u = y_[U] * sc_.v0, spring = xi * sc_.D;
    c.tangential_kinetic = 0.5 * s_.tangential.m_t * u * u;
    c.tangential_spring = 0.5 * s_.tangential.k_t * spring * spring;
  }
  rec_.finish_stuck(t * sc_.T, c, work());
}

void EventLoop::finish_exit(double t) {
  const double u_out = ctx_.oblique ? y_[U] * sc_.v0 : NAN;
  rec_.finish_exit(t * sc_.T, std::fabs(y_[V]) * sc_.v0, u_out, work());
}

}  // namespace luding::integrate::detail
