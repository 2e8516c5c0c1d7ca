// Energy bookkeeping of the GSL loop (docs/integrator.md §1, §2 "At the event", §6): the work
// integrals reported at an event or at the end, and the energy projection of undamped branches.
#include <cmath>

#include "loop.hpp"

namespace luding::integrate::detail {

Work EventLoop::work() const {
  const double e = sc_.energy_unit();
  return {plastic_at(y_) * e, viscous_at(y_) * e, ctx_.oblique ? y_[WF] * e : 0.0};
}

// W_p = ∫ f_hys δ' dt is, on one branch, ∫ f_hys dδ from the entry: a closed form of δ alone
// (f_hys depends on δ only there), summed over the branches as the exact solver sums its pieces.
// As an integrated component it carried the integration error of every branch: over ~3e4
// re-contacts of an f0 well (~1e-12 each) 4.5e-8 of the dynamic energy; and it cost a component.
double EventLoop::plastic_at(const State& y) const { return wp_entry_ + ctx_.bf.hysteretic_work(x_entry_, y[X]); }

// On the limitForce dent W_v' = −f_hys v (the clip, undamped): W_v too is a closed form there.
// Integrated, it would carry the error of the step across the kink of f_hys at δ0 (no event
// there), 1e-9 of the impact energy — which W_p, integrated as well, used to cancel in the sum.
double EventLoop::viscous_at(const State& y) const {
  return ctx_.bf.hclip ? wv_entry_ - ctx_.bf.hysteretic_work(x_entry_, y[X]) : y[WV];
}

// An undamped branch conserves ½ δ'² + ∫ (k δ + c) dδ (scaled): the event state is put back on
// the energy of the branch entry (at a turning point by moving δ, δ' = 0; at a level by |δ'|, δ on
// the level), so the integration error of a branch does not carry over to the next. Corrections
// beyond the integration accuracy (a grazing state, where the energy fixes neither) are left.
void EventLoop::project_energy(bool turning, State& y) const {
  const BranchForce& bf = ctx_.bf;
  constexpr double kMaxCorrection = 1e-8;
  const double kinetic = 0.5 * v_entry_ * v_entry_;
  if (turning) {  // Newton on ½ v_entry² = U(δ) − U(δ_entry), dU/dδ = F at δ' = 0
    const double dx = (kinetic - bf.potential_rise(x_entry_, y[X])) / (bf.k * y[X] + bf.c);
    if (std::isfinite(dx) && std::fabs(dx) <= kMaxCorrection * (1.0 + std::fabs(y[X]))) y[X] += dx;
    return;
  }
  const double v2 = 2.0 * (kinetic - bf.potential_rise(x_entry_, y[X]));
  if (!(v2 > 0.0) || y[V] == 0.0) return;
  const double v = std::copysign(std::sqrt(v2), y[V]);
  if (std::fabs(v - y[V]) <= kMaxCorrection * std::fabs(y[V])) y[V] = v;
}

}  // namespace luding::integrate::detail
