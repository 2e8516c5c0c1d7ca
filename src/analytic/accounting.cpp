// What every piece adds to the result, each quantity computed on its own (so that the energy
// balance impact = rebound + plastic + viscous + left is a real check):
// plastic = ∫ f_hys dδ of the piecewise-linear f_hys, viscous = ∫ γ δ'² dt of the closed form.
// account() adds a piece to the run's Tally; finish() hands the run's totals to the ledger
// (model/ledger.hpp), which closes the balance as for the GSL loop and Verlet.
#include <algorithm>
#include <utility>

#include "model/energy.hpp"
#include "model/law.hpp"
#include "solver.hpp"

namespace luding::analytic::detail {

using model::Branch;

Oscillator Solver::scaled(const model::LinearForce& lf) const {
  return {lf.k / sc_.k1, lf.gamma / ratio_unit_, -lf.c / force_unit_};
}

// f_hys = k δ + (c − f0) on the branches in contact (F_n = f_hys + f0 + γ δ', eq. 7); scaled.
double Solver::hysteretic_offset(const model::LinearForce& lf) const { return (lf.c - p_.f0) / force_unit_; }

// lf_ = model::branch_force of (b_, h_, γ), recomputed only when one of them changed: an event
// records the force on the new branch, and the next piece starts on that same branch.
const model::LinearForce& Solver::force_now() {
  if (lf_key_.b != b_ || !(lf_key_.delta_max == h_.delta_max) || !(lf_key_.gamma == gamma_)) {
    lf_ = model::branch_force(p_, h_, b_, gamma_);
    lf_key_ = {b_, h_.delta_max, gamma_};
  }
  return lf_;
}

double Solver::force_si(Branch b, double x, double v) const {
  const model::LinearForce lf = model::branch_force(p_, h_, b, gamma_);
  return lf.k * x * sc_.D + lf.c + lf.gamma * v * sc_.v0;
}

// model::conservative_potential (eq. 7, 8) at scaled x, in units of k1 D².
double Solver::conservative_potential(double x) const {
  return model::conservative_potential(p_, x * sc_.D) / (force_unit_ * sc_.D);
}

// Adds one piece to the run's tally. (Accumulated in place, not returned: this runs for every
// piece of every collision, and a returned Tally costs ~2 % of the instructions of a collision.)
void Solver::account(const Motion& mo, double t_end, const Phase& end) {
  Tally& t = tally_;
  const Oscillator& o = mo.oscillator();
  const double x0 = mo.x0();
  t.max_x = larger(larger(t.max_x, x0), end.x);  // x is monotone on the piece
  // F_n / (k1 D) = −x'': undamped it is monotone in x; damped its extrema are zeros of x'''.
  t.max_f = larger(larger(t.max_f, -mo.a0()), -mo.accel(end));
  if (o.eta > 0.0) {
    Zero z = mo.next_zero(mo.j0(), mo.s0());
    for (int k = 0; k < 2 && z.t < t_end; ++k, z.t += z.period) {
      t.max_f = larger(t.max_f, -mo.accel(mo.at(z.t)));
    }
    t.viscous += 2.0 * o.eta * mo.speed_squared_integral(t_end, end);
  }
  if (model::in_contact(b_)) {
    t.contact += t_end;
    t.plastic += (end.x - x0) * (o.w2 * 0.5 * (x0 + end.x) + hysteretic_offset(lf_));
    if (b_ == Branch::free && model::clipping(p_)) {
      const double work = clipped_work(x0, end.x);
      t.plastic += work;
      t.viscous -= work;
    }
  }
}

// limitForce: on the clipped dent F_n = 0, but the law's f_hys = k2 (δ − δ0) > 0 down to δ0
// (eq. 5). `plastic` is ∫ f_hys dδ of the law (as in the GSL and Verlet engines), so the spring
// part is counted there and the clip that swallows it as dissipation in `viscous`.
double Solver::clipped_work(double x0, double x1) const {
  const model::Line l = model::unloading_line(p_, h_.delta_max);
  const double k2 = l.k2 / sc_.k1, d0 = l.delta0 / sc_.D;
  const double a = std::fmax(x0 - d0, 0.0), b = std::fmax(x1 - d0, 0.0);
  return 0.5 * k2 * (b * b - a * a);
}

void Solver::sample(const Motion& mo, double t_end) {
  const int n = std::max(1, o_.samples_per_piece);
  for (int i = 0; i < n; ++i) {
    const double t = t_end * i / n;
    const Phase ph = mo.at(t);
    ledger_.result().trajectory.push_back(
        {(t_ + t) * sc_.T, ph.x * sc_.D, ph.v * sc_.v0, -mo.accel(ph) * sc_.k1 * sc_.D, b_});
  }
}

// The pair left the range at |v_| (scaled: the restitution): the ledger closes the run.
bool Solver::exit() {
  const double e = std::fabs(v_);
  ledger_.exit(e, e * sc_.v0, tally_.contact * sc_.T, 0.5, 0.5 * e * e, {tally_.plastic, tally_.viscous, 0.0});
  return false;
}

model::CollisionResult Solver::finish(ExactReport& report) {
  ledger_.observe(tally_.max_x * sc_.D, tally_.max_f * sc_.k1 * sc_.D);
  model::CollisionResult& r = ledger_.result();
  r.solver.steps = pieces_;
  r.solver.rhs_evaluations = evals_ + pieces_;
  r.solver.events = ledger_.events();
  if (o_.record_trajectory) {
    r.trajectory.push_back({t_ * sc_.T, x_ * sc_.D, v_ * sc_.v0, force_si(b_, x_, v_), b_});
  }
  report.energy_left = r.energy.left;
  report.pieces = pieces_;
  return ledger_.take();
}

}  // namespace luding::analytic::detail
