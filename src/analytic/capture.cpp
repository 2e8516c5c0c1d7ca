// Capture (docs/exact-solver.md "Sticking"): decided by model::trap_on_line at every entry to an
// un/reloading line and at every turning point on it, or — when the closed form shows that no
// armed guard is ever crossed again — by the limit of the motion itself. Never by a time-out.
#include <stdexcept>
#include <string>

#include "model/law.hpp"
#include "model/trap.hpp"
#include "solver.hpp"

namespace luding::analytic::detail {

using model::Branch;

bool Solver::trapped_on_line() {
  if (b_ != Branch::unloading && b_ != Branch::plastic_limit) return false;
  const model::Trap t = model::trap_on_line(p_, h_, b_, x_ * sc_.D, v_ * sc_.v0, sc_.m, gamma_,
                                            o_.trap_rel_tol);
  if (!t.trapped) return false;
  force_now();
  if (gamma_ > 0.0) {  // damped: rest at δeq = δ0 − f0/k2
    const Motion mo(scaled(lf_), x_, v_);
    tail(mo, t.rest / sc_.D);
    res_.rest_overlap = t.rest;
    finish_capture(t.rest / sc_.D, 0.0, stored_energy(t.rest / sc_.D));
  } else {  // undamped: the orbit [low, high] on the line, for ever
    res_.orbit = true;
    res_.orbit_low = t.low;
    res_.orbit_high = t.high;
    const double high = t.high / sc_.D;
    max_x_ = std::fmax(max_x_, high);
    max_f_ = std::fmax(max_f_, (lf_.k * t.high + lf_.c) / force_unit_);
    finish_capture(x_, v_, stored_energy(x_));
  }
  return true;
}

// Reset `none` (model.md A2): the adhesive branch (or the dent, kc = 0) keeps the line, so the
// potential is fixed and capture is decided by model::trap_through_adhesion (the GSL loop and
// Verlet use the same): from rest at δ the motion climbs the line to `high`; unless that reaches
// the line's top (reload), undamped it is a periodic orbit through both branches [δ, high];
// damped it can only lose energy and settles at the line's equilibrium δeq = δ0 − f0/k2 (> δmin
// for f0 ≤ 0) after infinitely many passes, whose work is path independent here (fixed
// f_hys(δ)): the tail's viscous loss is the drop of the mechanical energy.
bool Solver::trapped_through_adhesion() {
  if (b_ != Branch::adhesive && b_ != Branch::free) return false;
  const model::Trap t = model::trap_through_adhesion(p_, h_, x_ * sc_.D, gamma_, o_.trap_rel_tol);
  if (!t.trapped) return false;
  force_now();
  const model::Line l = model::unloading_line(p_, h_.delta_max);
  const double f = p_.f0 / force_unit_, k2 = l.k2 / sc_.k1, d0 = l.delta0 / sc_.D;
  const double high = t.high / sc_.D;
  max_x_ = std::fmax(max_x_, high);  // reached on the first climb (damped: bounded by it)
  if (gamma_ > 0.0) {
    // ∫ f_hys dδ from x_ to eq: adhesive part, then the line (f_hys = k2 (δ − δ0)).
    const double kc = p_.kc / sc_.k1, dmin = model::delta_min(p_, l) / sc_.D, eq = t.rest / sc_.D;
    const double work = -0.5 * kc * (dmin * dmin - x_ * x_) +
                        0.5 * k2 * ((eq - d0) * (eq - d0) - (dmin - d0) * (dmin - d0));
    plastic_ += work;
    viscous_ += -work - f * (eq - x_);  // ½ v² = 0 at both ends
    res_.rest_overlap = t.rest;
    finish_capture(eq, 0.0, 0.5 * k2 * (eq - d0) * (eq - d0));
    return true;
  }
  res_.orbit = true;
  res_.orbit_low = t.low;
  res_.orbit_high = t.high;
  max_f_ = std::fmax(max_f_, k2 * (high - d0) + f);
  finish_capture(x_, 0.0, stored_energy(x_));
  return true;
}

// No armed guard is crossed on the final piece: the motion settles at its limit (the
// equilibrium of a damped line or of the loading line, or where the damped drift in the dent
// stops, δ + m* δ'/γ when f0 = 0).
bool Solver::settle(const Motion& mo) {
  const double x_end = mo.limit();
  if (!std::isfinite(x_end)) {
    throw std::logic_error("luding::analytic::collide: unbounded motion on branch " +
                           std::string(model::branch_name(b_)) + " crosses no guard");
  }
  ++pieces_;
  tail(mo, x_end);
  if (b_ == Branch::loading) {  // δmax → δeq: the line of the rest point
    h_.delta_max = x_end * sc_.D;
    res_.residual_overlap = model::unloading_line(p_, h_.delta_max).delta0;
  }
  res_.rest_overlap = x_end * sc_.D;
  finish_capture(x_end, 0.0, stored_energy(x_end));
  return false;
}

// The infinite tail from the current state to rest at x_end on the current branch: its
// viscous loss ∫0^∞ γ δ'² dt (closed form), hysteretic work, and the extrema it still reaches.
void Solver::tail(const Motion& mo, double x_end) {
  const Oscillator& o = mo.oscillator();
  if (o.eta > 0.0) viscous_ += 2.0 * o.eta * mo.speed_squared_integral_to_rest();
  if (model::in_contact(b_)) {
    plastic_ += (x_end - x_) * (o.w2 * 0.5 * (x_ + x_end) + hysteretic_offset(lf_));
  }
  max_f_ = std::fmax(max_f_, -mo.a0());
  const Zero turn = mo.next_turning();
  if (std::isfinite(turn.t)) max_x_ = std::fmax(max_x_, mo.at(turn).x);
  Zero z = mo.next_zero(mo.j0(), mo.s0());  // dF/dt = 0: the force extrema still ahead
  for (int k = 0; k < 2 && std::isfinite(z.t); ++k, z.t += z.period) {
    max_f_ = std::fmax(max_f_, -mo.accel(mo.at(z.t)));
  }
  max_x_ = std::fmax(max_x_, std::fmax(x_, x_end));
}

// Elastic energy the hysteretic force would give back from x_end to the line's force-free δ0
// along the current branch: ½ f_hys²/k2 on a line (the loading rest point is its line's top);
// below δmin on the adhesive branch (reset none) also the adhesive part ½ kc (δmin² − δ²).
double Solver::stored_energy(double x_end) const {
  if (b_ == Branch::loading || b_ == Branch::unloading || b_ == Branch::plastic_limit) {
    const double k2 = b_ == Branch::loading ? model::unloading_line(p_, h_.delta_max).k2 : lf_.k;
    const double fh = lf_.k / sc_.k1 * x_end + hysteretic_offset(lf_);  // f_hys / (k1 D)
    return 0.5 * fh * fh / (k2 / sc_.k1);
  }
  if (p_.conv.adhesive_reset != model::AdhesiveReset::none) return 0.0;  // dent: f_hys = 0
  const model::Line l = model::unloading_line(p_, h_.delta_max);
  const double dmin = model::delta_min(p_, l) / sc_.D, d0 = l.delta0 / sc_.D;
  return 0.5 * l.k2 / sc_.k1 * (dmin - d0) * (dmin - d0) +
         0.5 * p_.kc / sc_.k1 * (dmin * dmin - x_end * x_end);
}

// Energy the captured pair keeps (ExactReport::energy_left): kinetic + the stored elastic energy
// (not dissipated: taken out of `plastic`) + the potential of f0 and the non-contact force.
void Solver::finish_capture(double x_end, double v_end, double stored) {
  res_.stuck = true;
  plastic_ -= stored;
  left_ = 0.5 * v_end * v_end + stored + conservative_potential(x_end);
  record(model::EventKind::stuck);
}

}  // namespace luding::analytic::detail
