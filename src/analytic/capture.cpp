// Capture (docs/exact-solver.md "Sticking"): decided by model::trap_on_line at every entry to an
// un/reloading line and at every turning point on it, or — when the closed form shows that no
// armed guard is ever crossed again — by the limit of the motion itself. Never by a time-out.
// Each decision returns a Captured value (what the tail adds, what the pair keeps, where it
// ends); close() commits it to the run and the ledger.
#include <stdexcept>
#include <string>

#include "model/law.hpp"
#include "model/trap.hpp"
#include "solver.hpp"

namespace luding::analytic::detail {

using model::Branch;

// lf_ is the force of (b_, h_, γ) here: every caller follows an event (record) or a turning
// point of the piece that computed it.
std::optional<Captured> Solver::trapped_on_line() const {
  if (b_ != Branch::unloading && b_ != Branch::plastic_limit) return std::nullopt;
  const model::Trap t = model::trap_on_line(p_, h_, b_, x_ * sc_.D, v_ * sc_.v0, sc_.m, gamma_, o_.trap_rel_tol);
  if (!t.trapped) return std::nullopt;
  Captured c;
  if (gamma_ > 0.0) {  // damped: rest at δeq = δ0 − f0/k2
    const Motion mo(scaled(lf_), x_, v_);
    const double rest = t.rest / sc_.D;
    c.tail = tail(mo, rest);
    c.ending.rest = t.rest;
    c.kept = kept(rest, 0.0, stored_energy(rest, h_));
  } else {  // undamped: the orbit [low, high] on the line, for ever
    c.ending = {true, t.low, t.high, NAN};
    c.tail.max_x = t.high / sc_.D;
    c.tail.max_f = (lf_.k * t.high + lf_.c) / force_unit_;
    c.kept = kept(x_, v_, stored_energy(x_, h_));
  }
  return c;
}

// Reset `none` (model.md A2): the adhesive branch (or the dent, kc = 0) keeps the line, so the
// potential is fixed and capture is decided by model::trap_through_adhesion (the GSL loop and
// Verlet use the same): from rest at δ the motion climbs the line to `high`; unless that reaches
// the line's top (reload), undamped it is a periodic orbit through both branches [δ, high];
// damped it can only lose energy and settles at the line's equilibrium δeq = δ0 − f0/k2 (> δmin
// for f0 ≤ 0) after infinitely many passes, whose work is path independent here (fixed
// f_hys(δ)): the tail's viscous loss is the drop of the mechanical energy.
std::optional<Captured> Solver::trapped_through_adhesion() const {
  if (b_ != Branch::adhesive && b_ != Branch::free) return std::nullopt;
  const model::Trap t = model::trap_through_adhesion(p_, h_, x_ * sc_.D, gamma_, o_.trap_rel_tol);
  if (!t.trapped) return std::nullopt;
  const model::Line l = model::unloading_line(p_, h_.delta_max);
  const double f = p_.f0 / force_unit_, k2 = l.k2 / sc_.k1, d0 = l.delta0 / sc_.D;
  const double high = t.high / sc_.D;
  Captured c;
  c.tail.max_x = high;  // reached on the first climb (damped: bounded by it)
  if (gamma_ > 0.0) {
    // ∫ f_hys dδ from x_ to eq: adhesive part, then the line (f_hys = k2 (δ − δ0)).
    const double kc = p_.kc / sc_.k1, dmin = model::delta_min(p_, l) / sc_.D, eq = t.rest / sc_.D;
    const double work =
        -0.5 * kc * (dmin * dmin - x_ * x_) + 0.5 * k2 * ((eq - d0) * (eq - d0) - (dmin - d0) * (dmin - d0));
    c.tail.plastic = work;
    c.tail.viscous = -work - f * (eq - x_);  // ½ v² = 0 at both ends
    c.ending.rest = t.rest;
    c.kept = kept(eq, 0.0, 0.5 * k2 * (eq - d0) * (eq - d0));
    return c;
  }
  c.ending = {true, t.low, t.high, NAN};
  c.tail.max_f = k2 * (high - d0) + f;
  c.kept = kept(x_, 0.0, stored_energy(x_, h_));
  return c;
}

// No armed guard is crossed on the final piece: the motion settles at its limit (the
// equilibrium of a damped line or of the loading line, or where the damped drift in the dent
// stops, δ + m* δ'/γ when f0 = 0).
Captured Solver::settle(const Motion& mo) const {
  const double x_end = mo.limit();
  if (!std::isfinite(x_end)) {
    throw std::logic_error("luding::analytic::collide: unbounded motion on branch " +
                           std::string(model::branch_name(b_)) + " crosses no guard");
  }
  Captured c;
  c.tail = tail(mo, x_end);
  model::History h = h_;
  if (b_ == Branch::loading) {  // δmax → δeq: the line of the rest point
    h.delta_max = c.delta_max = x_end * sc_.D;
  }
  c.ending.rest = x_end * sc_.D;
  c.kept = kept(x_end, 0.0, stored_energy(x_end, h));
  return c;
}

// The infinite tail from the current state to rest at x_end on the current branch: its
// viscous loss ∫0^∞ γ δ'² dt (closed form), hysteretic work, and the extrema it still reaches.
Tally Solver::tail(const Motion& mo, double x_end) const {
  Tally t;
  const Oscillator& o = mo.oscillator();
  if (o.eta > 0.0) t.viscous = 2.0 * o.eta * mo.speed_squared_integral_to_rest();
  if (model::in_contact(b_)) {
    t.plastic = (x_end - x_) * (o.w2 * 0.5 * (x_ + x_end) + hysteretic_offset(lf_));
  }
  t.max_f = -mo.a0();
  const Zero turn = mo.next_turning();
  if (std::isfinite(turn.t)) t.max_x = mo.at(turn).x;
  Zero z = mo.next_zero(mo.j0(), mo.s0());  // dF/dt = 0: the force extrema still ahead
  for (int k = 0; k < 2 && std::isfinite(z.t); ++k, z.t += z.period) {
    t.max_f = larger(t.max_f, -mo.accel(mo.at(z.t)));
  }
  t.max_x = larger(larger(t.max_x, x_), x_end);
  return t;
}

// Elastic energy the hysteretic force would give back from x_end to the line's force-free δ0
// along the current branch, with history h: ½ f_hys²/k2 on a line (the loading rest point is
// its line's top); below δmin on the adhesive branch (reset none) also the adhesive part
// ½ kc (δmin² − δ²).
double Solver::stored_energy(double x_end, const model::History& h) const {
  if (b_ == Branch::loading || b_ == Branch::unloading || b_ == Branch::plastic_limit) {
    const double k2 = b_ == Branch::loading ? model::unloading_line(p_, h.delta_max).k2 : lf_.k;
    const double fh = lf_.k / sc_.k1 * x_end + hysteretic_offset(lf_);  // f_hys / (k1 D)
    return 0.5 * fh * fh / (k2 / sc_.k1);
  }
  if (p_.conv.adhesive_reset != model::AdhesiveReset::none) return 0.0;  // dent: f_hys = 0
  const model::Line l = model::unloading_line(p_, h.delta_max);
  const double dmin = model::delta_min(p_, l) / sc_.D, d0 = l.delta0 / sc_.D;
  return 0.5 * l.k2 / sc_.k1 * (dmin - d0) * (dmin - d0) + 0.5 * p_.kc / sc_.k1 * (dmin * dmin - x_end * x_end);
}

// Energy the captured pair keeps (ExactReport::energy_left), scaled: kinetic + the stored
// elastic energy + the potential of f0 and the non-contact force.
model::Kept Solver::kept(double x_end, double v_end, double stored) const {
  model::Kept k;
  k.kinetic = 0.5 * v_end * v_end;
  k.stored = stored;
  k.potential = conservative_potential(x_end);
  return k;
}

// Commits a capture: the tail's work and extrema, the history of a rest point, the ledger's
// closing balance and the `stuck` event (at the state of the decision). Ends the run.
bool Solver::close(const Captured& c) {
  tally_.add(c.tail);
  if (!std::isnan(c.delta_max)) {
    h_.delta_max = c.delta_max;
    ledger_.residual(model::unloading_line(p_, h_.delta_max).delta0);
  }
  const model::Work w{tally_.plastic, tally_.viscous, 0.0};
  ledger_.capture(0.5, w, c.kept, c.ending);
  record(model::EventKind::stuck);
  return false;
}

}  // namespace luding::analytic::detail
