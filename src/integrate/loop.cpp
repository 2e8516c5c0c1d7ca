#include "loop.hpp"

#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/check.hpp"
#include "model/damping.hpp"

namespace luding::integrate::detail {

namespace {
constexpr int kSamplesPerStep = 8;  // trajectory samples per accepted step (record_trajectory)

double step_cap(const BranchForce& bf, const TangentialModel& tm, bool oblique) {
  double w = std::sqrt(std::fabs(bf.k));
  double g = bf.local ? 2.0 : bf.g;  // eq. (10): γ ≤ 2 √(m* k1), i.e. 2 scaled
  if (oblique && bf.contact) {
    w = std::max(w, std::sqrt(tm.kt * tm.r));
    g = std::max(g, tm.gt * tm.r);
  }
  const double rate = std::max(w, 0.5 * g);
  return rate > 0.0 ? kCapFraction * M_PI / rate : INFINITY;
}

void validate(const model::LawParams& p, const model::Scene& s, const GslOptions& o) {
  auto need = [](bool ok, const char* what) {  // no std::string unless it fails
    if (!ok) throw std::invalid_argument(std::string("collide_gsl: ") + what);
  };
  if (const char* why = model::law_violation(p)) need(false, why);
  if (const char* why = model::scene_violation(s)) need(false, why);
  need(std::isfinite(s.pair.r_eff), "R* must be finite");
  need(o.rel_tol > 0.0 && o.abs_tol >= 0.0 && o.max_time_periods > 0.0,
       "needs rel_tol > 0, abs_tol >= 0, max_time_periods > 0");
  if (s.head_on()) return;
  need(s.angle_deg > 0.0 && s.angle_deg < 90.0, "impact angle must be in [0, 90) degrees");
  need(s.tangential.m_t > 0.0 && s.tangential.k_t >= 0.0 && s.tangential.gamma_t >= 0.0 && s.tangential.mu >= 0.0,
       "oblique impact needs m_t > 0, k_t >= 0, gamma_t >= 0, mu >= 0");
}
}  // namespace

EventLoop::EventLoop(const model::LawParams& p, const model::Scene& s, const GslOptions& o)
    : p_(p), s_(s), o_(o), rec_(p, s, o.record_trajectory, stepper_name(o.stepper)) {
  validate(p, s, o);
  sc_ = model::make_scaling(s.pair.m_eff, p.k1, s.approach_speed);
  local_ = {&p_, s.pair, sc_};
  ctx_.oblique = !s.head_on();
  if (ctx_.oblique) ctx_.tm = make_tangential(s, sc_);
  sys_ = make_system(ctx_);
  const gsl_odeiv2_step_type* type = stepper_type(o.stepper);
  main_ = pooled_driver(0, &sys_, type, h_, o.abs_tol, o.rel_tol);
  refine_ = pooled_driver(1, &sys_, type, h_, o.abs_tol, o.rel_tol);
  one_step_ = type == gsl_odeiv2_step_rk2 || type == gsl_odeiv2_step_rk4 || type == gsl_odeiv2_step_rkf45 ||
              type == gsl_odeiv2_step_rkck || type == gsl_odeiv2_step_rk8pd;
  t_limit_ = o.max_time_periods * 2.0 * M_PI;
  gamma_const_ = p.gamma_n;
}

model::CollisionResult EventLoop::run() {
  start();
  while (!rec_.closed()) {
    if (entry_decides()) break;
    if (passes_through()) continue;
    while (!step()) {
    }
  }
  model::CollisionResult& r = rec_.result();
  r.solver.steps = steps_;
  r.solver.rhs_evaluations = ctx_.rhs_calls;
  r.solver.events = events_;
  return std::move(r);
}

void EventLoop::start() {
  const bool range = model::has_non_contact(p_);  // t = 0 where the interaction begins
  y_.fill(0.0);
  y_[V] = 1.0;
  if (ctx_.oblique) y_[U] = s_.tangential_speed() / sc_.v0;
  if (range) {
    y_[X] = model::start_level(p_) / sc_.D;
    branch_ = model::Branch::non_contact;
    configure(true);
    record_event(0.0, model::EventKind::enter_range);
    return;
  }
  branch_ = model::Branch::loading;
  freeze_damping();
  configure(true);
  record_event(0.0, model::EventKind::contact_start);
  record_mode_change(ctx_.ts.mode, true);  // the mode the contact starts in
}

void EventLoop::freeze_damping() {
  touched_ = true;  // eq. (11) `impact`: St frozen at the speed of first touch
  if (p_.viscous.on && p_.conv.stokes == model::StokesMode::impact)
    gamma_const_ = model::damping_at(p_, s_.pair, std::fabs(y_[V]) * sc_.v0);
}

void EventLoop::configure(bool decide_tangential) {
  const LocalDamping* local = local_stokes(p_) ? &local_ : nullptr;
  ctx_.bf = make_branch_force(p_, sc_, hist_, branch_, gamma_const_, local);
  if (ctx_.oblique && decide_tangential) ctx_.ts = decide_mode(ctx_.tm, ctx_.bf, ctx_.ts, y_.data());
  armed_ = armed_guards(env(), branch_, y_.data());
  cap_ = step_cap(ctx_.bf, ctx_.tm, ctx_.oblique);
  const double h_last = h_branch_[static_cast<std::size_t>(branch_)];
  // A branch visited before starts at the step it ended with; not an uncapped free drift, where
  // any step is exact and the one remembered could reach the time limit in one go.
  if (h_last > 0.0 && std::isfinite(cap_)) h_ = h_last;
  x_entry_ = y_[X];
  wv_entry_ = y_[WV];
  v_entry_ = y_[V];
  f_valid_ = false;
  check(gsl_odeiv2_step_reset(main_->s), "odeiv2_step_reset");
  check(gsl_odeiv2_evolve_reset(main_->e), "odeiv2_evolve_reset");
}

void EventLoop::check(int status, const char* what) {
  if (ctx_.error) std::rethrow_exception(std::exchange(ctx_.error, nullptr));
  if (status == GSL_SUCCESS) return;
  throw_gsl(what, status,
            std::string("stepper ") + stepper_name(o_.stepper) + ", t = " + std::to_string(t_ * sc_.T) +
                " s on branch " + model::branch_name(branch_));
}

bool EventLoop::step() {
  const State ya = y_;
  const double ta = t_;
  double fa[kMaxDim], fb[kMaxDim];
  if (f_valid_)
    std::copy(f_start_, f_start_ + ctx_.dim(), fa);
  else
    ctx_.rhs(ya.data(), fa);
  h_ = std::min(h_, cap_);
  const double t1 = std::min(t_ + cap_, t_limit_);
  check(gsl_odeiv2_evolve_apply(main_->e, main_->c, main_->s, &sys_, &t_, t1, &h_, y_.data()), "odeiv2_evolve_apply");
  ++steps_;
  if (std::isfinite(cap_)) h_branch_[static_cast<std::size_t>(branch_)] = h_;  // the control's proposal here
  if (t_ >= t_limit_)
    throw std::runtime_error("collide_gsl: time limit of " + std::to_string(o_.max_time_periods) +
                             " periods 2π√(m*/k1) hit on branch " + model::branch_name(branch_) +
                             " (neither separated nor decided captured)");
  ctx_.rhs(y_.data(), fb);
  const Quintic q = hermite(t_ - ta, ya[X], ya[V], fa[V], y_[X], y_[V], fb[V]);
  std::optional<Hit> hit = first_crossing(env(), armed_, ya.data(), y_.data(), q);
  const std::optional<TangentialStep> tangential = tangential_step(q.h, ya, fa, y_, fb);
  if (!hit) {
    std::copy(fb, fb + ctx_.dim(), f_start_);  // the next step starts here, on the same branch
    f_valid_ = true;
    observe_step(ta, ya, q, 1.0, y_, tangential);
    sample_now(t_);
    // γ(|δ'|) of a local Stokes number changes along the motion; a damped motion may also have
    // converged to its equilibrium before the next turning point (a vanishing oscillation).
    return try_settle(t_) || try_converged(t_);
  }
  const Located e = locate_earliest(*hit, ta, ya, q);
  observe_step(ta, ya, q, (e.at.t - ta) / q.h, e.at.y, tangential);
  apply(armed_[e.index], e.at.t, e.at.y);
  return true;
}

std::optional<EventLoop::TangentialStep> EventLoop::tangential_step(double h, const State& ya, const double* fa,
                                                                    const State& yb, const double* fb) const {
  if (!ctx_.oblique || !o_.record_trajectory) return std::nullopt;
  return TangentialStep{hermite3(h, ya[U], fa[U], yb[U], fb[U]), hermite3(h, ya[XI], fa[XI], yb[XI], fb[XI])};
}

void EventLoop::observe_step(double ta, const State& ya, const Quintic& q, double s_end, const State& yb,
                             const std::optional<TangentialStep>& tangential) {
  rec_.observe(yb[X] * sc_.D, force_si(yb));
  const BranchForce& bf = ctx_.bf;
  if (o_.record_trajectory) {  // dense output for plots: the step's quintic interpolant
    for (int k = 1; k < kSamplesPerStep; ++k) {
      const double s = s_end * k / kSamplesPerStep, x = q.x(s), v = q.v(s);
      const double f = bf.force(x, v) * sc_.force_unit(), t = (ta + s * q.h) * sc_.T;
      if (tangential) {
        const model::TangentialSample ts = tangential_sample(x, v, tangential->u.y(s), tangential->xi.y(s));
        rec_.sample(t, x * sc_.D, v * sc_.v0, f, branch_, ts);
      } else {
        rec_.sample(t, x * sc_.D, v * sc_.v0, f, branch_);
      }
    }
  }
  if (!bf.contact || !(bf.local || bf.g > 0.0)) return;  // undamped: maxima sit at the events
  // Damped: F_n peaks where dF/dt = k δ' + γ δ'' changes sign from + to − inside the step.
  auto rate = [&](double s) { return bf.force_rate(q.x(s), q.v(s)); };
  if (!(bf.force_rate(ya[X], ya[V]) > 0.0 && rate(s_end) <= 0.0)) return;
  const double s = bisect_crossing(rate, 0.0, s_end, -1);
  const State y = integrate_to(ta, ya, ta + s * q.h);
  rec_.observe(y[X] * sc_.D, force_si(y));
}

// A damped capture decided while the overlap still grows (entering the kp line at δ* upwards, or
// a line from rest below its equilibrium) has its compression peak still ahead: the exact solver
// takes it from the closed form of the tail. Here the branch is integrated on to that turning
// point (the trap guarantees no guard is crossed before it) and the maxima observed on the way;
// the state of the decision is kept, so the event and the energies are those of the entry.
void EventLoop::observe_to_turn() {
  const double a0 = -ctx_.bf.force(y_[X], y_[V]);
  if (!(y_[V] > 0.0 || (y_[V] == 0.0 && a0 > 0.0))) return;  // heading down: the peak is behind
  // A trapped motion stays below its line's top δmax, already reached (or lowered by a reset
  // from a reached one); only the elastic core of the kp line has no top (model/trap.hpp).
  const bool core = p_.conv.above_plastic_limit == model::AbovePlasticLimit::kp_line &&
                    (branch_ == model::Branch::plastic_limit || hist_.delta_max >= model::delta_star(p_));
  if (!core && hist_.delta_max <= rec_.result().max_overlap) return;
  const BranchForce& bf = ctx_.bf;
  const double g = bf.g_at(y_[V]), disc = g * g - 4.0 * bf.k;
  if (bf.k > 0.0 && disc >= 0.0) {  // over- or critically damped: turns ahead iff (creep_rest)
    const double eq = -bf.c / bf.k, s2 = 0.5 * (-g - std::sqrt(disc));
    if (!(y_[V] * (y_[V] - s2 * (y_[X] - eq)) > 0.0)) {
      rec_.observe(std::max(y_[X], eq) * sc_.D, 0.0);  // creeps up to δeq (F = 0 there)
      return;
    }
  }
  State y = y_;
  double t = t_, h = std::min(h_, cap_);
  check(gsl_odeiv2_evolve_reset(main_->e), "odeiv2_evolve_reset");
  while (t < t_limit_) {  // under-damped: turns within π/ω_d
    const State ya = y;
    const double ta = t;
    double fa[kMaxDim], fb[kMaxDim];
    ctx_.rhs(ya.data(), fa);
    check(gsl_odeiv2_evolve_apply(main_->e, main_->c, main_->s, &sys_, &t, std::min(t + cap_, t_limit_), &h, y.data()),
          "odeiv2_evolve_apply (peak of a capture)");
    ctx_.rhs(y.data(), fb);
    const Quintic q = hermite(t - ta, ya[X], ya[V], fa[V], y[X], y[V], fb[V]);
    observe_step(ta, ya, q, 1.0, y, tangential_step(q.h, ya, fa, y, fb));
    if (y[V] > 0.0) continue;
    // δ is stationary at the turn: re-integrated to the interpolant's estimate of it, δ is exact
    // to second order in that estimate's error.
    const double s = bisect_crossing([&](double u) { return q.v(u); }, 0.0, 1.0, -1);
    State top = integrate_to(ta, ya, ta + s * q.h);
    top[V] = 0.0;
    rec_.observe(top[X] * sc_.D, force_si(top));
    return;
  }
  throw std::runtime_error("collide_gsl: time limit hit looking for the peak after a capture on branch " +
                           std::string(model::branch_name(branch_)));
}

}  // namespace luding::integrate::detail
