// The rigid_body engine's event loop (docs/oblique.md §3): adaptive GSL steps with the right-hand
// side fixed to the current normal branch and tangential mode; after each accepted step the armed
// switching functions (model::guards of the branch, the tangential mode's) are compared at both
// ends; the earliest crossing is bracketed (Illinois) on one-step re-integrations from the step's
// start and the history committed there (model::commit), as the GSL event loop does.
#include <gsl/gsl_errno.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "gsl_handles.hpp"
#include "model/check.hpp"
#include "model/damping.hpp"
#include "model/law.hpp"
#include "rigid_body_run.hpp"

namespace luding::integrate {

namespace detail::rigid {

namespace {
void need(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("rigid_body: " + what);
}
}  // namespace

Run::Run(const model::LawParams& p, const model::Scene& s, const GslOptions& o) : p_(p), s_(s), o_(o) {
  if (const char* why = model::law_violation(p)) need(false, why);
  if (const char* why = model::scene_violation(s)) need(false, why);
  need(!(p.viscous.on && p.conv.stokes == model::StokesMode::local),
       "conventions.stokes local (damping at the instantaneous speed) is not supported with "
       "conventions.kinematics rigid_body; use conventions.stokes impact");
  need(std::isfinite(s.body_i.mass) && s.body_i.radius > 0.0 && s.body_i.inertia > 0.0,
       "body i needs a finite mass, radius and inertia (Scene::body_i)");
  need(s.body_j.wall() || (s.body_j.radius > 0.0 && s.body_j.inertia > 0.0), "body j needs a radius and inertia");
  need(s.head_on() || (s.tangential.k_t >= 0.0 && s.tangential.gamma_t >= 0.0 && s.tangential.mu >= 0.0),
       "oblique impact needs k_t >= 0, gamma_t >= 0, mu >= 0");
  sc_ = model::make_scaling(s.pair.m_eff, p.k1, s.approach_speed);
  m_.wall = s.body_j.wall();
  m_.Ri = s.body_i.radius / sc_.D;
  m_.Ii = s.body_i.inertia / (sc_.m * sc_.D * sc_.D);
  m_.Rj = m_.wall ? 0.0 : s.body_j.radius / sc_.D;
  m_.Ij = m_.wall ? INFINITY : s.body_j.inertia / (sc_.m * sc_.D * sc_.D);
  m_.S = m_.Ri + m_.Rj;
  m_.kt = s.tangential.k_t / sc_.k1;
  m_.gt = s.tangential.gamma_t / sc_.gamma_unit();
  m_.mu = s.head_on() ? 0.0 : s.tangential.mu;
  m_.kc = p.kc / sc_.k1;
  m_.f0 = p.f0 / sc_.force_unit();
  sys_ = {&Run::gsl_rhs, &Run::gsl_jacobian, kDim, this};
  drv_ = pooled_driver(0, &sys_, stepper_type(o.stepper), h_, o.abs_tol, o.rel_tol);
  locate_ = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, kDim);
  if (!locate_) throw std::runtime_error("GSL: cannot allocate the rigid_body locating stepper");
  gamma_si_ = p.gamma_n;
  // The energy E of the capture bound never grows: head-on and μ = 0 (no tangential force), μ = ∞
  // (always sticking: −γ_t u_s²) or γ_t = 0 (slip on the cone: S ≥ 0 bounds the spring's gain
  // by the slip work). Sliding with γ_t > 0 can feed the spring reset at the end of a slip.
  proof_holds_ = s.head_on() || m_.mu == 0.0 || std::isinf(m_.mu) || m_.gt == 0.0;
}

int Run::gsl_jacobian(double, const double y[], double* dfdy, double dfdt[], void* self) {
  auto* r = static_cast<Run*>(self);
  double yp[kDim], fp[kDim], fm[kDim];
  for (int i = 0; i < kDim; ++i) yp[i] = y[i];
  for (int j = 0; j < kDim; ++j) {
    const double h = 1e-6 * std::fmax(1.0, std::fabs(y[j]));  // ~ε^(1/3): central differences
    yp[j] = y[j] + h;
    rhs(r->m_, yp, fp);
    yp[j] = y[j] - h;
    rhs(r->m_, yp, fm);
    yp[j] = y[j];
    for (int i = 0; i < kDim; ++i) dfdy[i * kDim + j] = (fp[i] - fm[i]) / (2.0 * h);
  }
  r->rhs_count_ += 2 * kDim;
  for (int i = 0; i < kDim; ++i) dfdt[i] = 0.0;
  return GSL_SUCCESS;
}

void Run::configure(bool decide) {
  const model::LinearForce lf = model::branch_force(p_, hist_, branch_, gamma_si_);
  m_.k = lf.k / sc_.k1;
  m_.c = lf.c / sc_.force_unit();
  m_.g = lf.gamma / sc_.gamma_unit();
  m_.contact = model::in_contact(branch_);
  const Mode before = m_.mode;
  const int s_before = m_.s;
  if (decide) decide_mode(m_, y_);
  mode_changed_ = !s_.head_on() && m_.contact && (m_.mode != before || m_.s != s_before);
  arm();
  // Step cap: a quarter of the fastest half period (normal line, tangential spring on m_t).
  const double mt_inv = 1.0 + m_.Ri * m_.Ri / m_.Ii + (m_.wall ? 0.0 : m_.Rj * m_.Rj / m_.Ij);
  double w = std::sqrt(std::fabs(m_.k)), g = m_.g;
  if (m_.contact) {
    w = std::fmax(w, std::sqrt(m_.kt * mt_inv));
    g = std::fmax(g, m_.gt * mt_inv);
  }
  const double rate = std::fmax(w, 0.5 * g);
  cap_ = rate > 0.0 ? kCapFraction * M_PI / rate : INFINITY;
  gsl_odeiv2_driver_reset(drv_);
}

void Run::arm() {
  armed_.clear();
  const model::Guards gs = model::guards(p_, hist_, branch_);
  for (int i = 0; i < gs.count; ++i) armed_.push_back({true, gs.list[i], TSwitch::stick_plus, gs.list[i].direction});
  if (!m_.contact || std::isinf(m_.mu) || s_.head_on()) return;
  if (m_.mode == Mode::stick) {
    armed_.push_back({false, {}, TSwitch::stick_plus, +1});
    armed_.push_back({false, {}, TSwitch::stick_minus, +1});
  } else if (m_.mode == Mode::slip) {
    armed_.push_back({false, {}, TSwitch::slip_end, -1});
    armed_.push_back({false, {}, TSwitch::coulomb_zero, coulomb_base(m_, y_) > 0.0 ? -1 : +1});
  }
}

double Run::value(const Guard& g, const double* y) const {
  if (!g.normal) return tswitch_value(m_, g.tk, y);
  return model::switch_value(p_, hist_, g.g.kind, delta_si(y), y[VEL] * sc_.v0, m_.g * sc_.gamma_unit());
}

// The crossing of g inside [0, h] from ya, by Illinois on one-step re-integrations; the state on
// the crossed side goes to `out`, its offset is returned.
double Run::locate(const Guard& g, double ga, const double* ya, double h, double* out) {
  double err[kDim];
  auto at = [&](double tau, double* y) {
    for (int i = 0; i < kDim; ++i) y[i] = ya[i];
    gsl_odeiv2_step_reset(locate_);
    const int st = gsl_odeiv2_step_apply(locate_, t_, tau, y, err, nullptr, nullptr, &sys_);
    if (st != GSL_SUCCESS) throw_gsl("gsl_odeiv2_step_apply", st, "rigid_body event location");
    return value(g, y);
  };
  double lo = 0.0, hi = h, flo = ga, fhi = at(h, out);
  if (!crossed(g, flo, fhi)) return -1.0;  // the re-integrated step does not cross: no event
  int side = 0;
  for (int it = 0; it < 200 && hi - lo > 4e-16 * (t_ + hi); ++it) {
    double mid = (lo * fhi - hi * flo) / (fhi - flo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    double y[kDim];
    const double fm = at(mid, y);
    if (crossed(g, flo, fm)) {
      hi = mid, fhi = fm;
      for (int i = 0; i < kDim; ++i) out[i] = y[i];
      if (side == -1) flo *= 0.5;
      side = -1;
    } else {
      lo = mid, flo = fm;
      if (side == +1) fhi *= 0.5;
      side = +1;
    }
  }
  return hi;
}


// One accepted step; the earliest armed crossing inside it, if any, is located and applied.
void Run::step(double t_limit, std::vector<double>& ga) {
  double ya[kDim];
  for (int i = 0; i < kDim; ++i) ya[i] = y_[i];
  const double ta = t_;
  ga.clear();
  for (const Guard& g : armed_) ga.push_back(value(g, ya));
  double h = std::fmin(h_, cap_), t = t_;
  const int st = gsl_odeiv2_evolve_apply(drv_->e, drv_->c, drv_->s, &sys_, &t, t_limit + 1.0, &h, y_);
  if (st != GSL_SUCCESS) throw_gsl("gsl_odeiv2_evolve_apply", st, "rigid_body");
  ++steps_;
  h_ = h;
  const double taken = t - ta;
  entered_ = false;
  // The earliest crossing of any armed guard inside the step.
  int best = -1;
  double best_tau = INFINITY, best_y[kDim];
  for (std::size_t i = 0; i < armed_.size(); ++i) {
    if (!crossed(armed_[i], ga[i], value(armed_[i], y_))) continue;
    double yl[kDim];
    const double tau = locate(armed_[i], ga[i], ya, taken, yl);
    if (tau >= 0.0 && tau < best_tau) {
      best = static_cast<int>(i), best_tau = tau;
      for (int k = 0; k < kDim; ++k) best_y[k] = yl[k];
    }
  }
  if (best < 0) {
    t_ = t;
    r_.max_overlap = std::fmax(r_.max_overlap, delta_si(y_));
    r_.max_force = std::fmax(r_.max_force, force_si(y_));
    sample();
    return;
  }
  t_ = ta + best_tau;
  for (int k = 0; k < kDim; ++k) y_[k] = best_y[k];
  r_.max_overlap = std::fmax(r_.max_overlap, delta_si(y_));
  r_.max_force = std::fmax(r_.max_force, force_si(y_));
  const Guard fired = armed_[static_cast<std::size_t>(best)];  // arm() replaces armed_
  const std::vector<Guard> before = armed_;
  apply(fired);
  apply_simultaneous(before, ga, fired);
}

model::CollisionResult Run::run() {
  const double tan0 = std::tan(s_.angle_deg * M_PI / 180.0);
  y_[DEL] = model::start_level(p_) / sc_.D;
  y_[VEL] = 1.0;
  y_[PHI] = m_.wall ? 0.0 : kPhi0;
  y_[ELL] = m_.wall ? tan0 : -(m_.S - y_[DEL]) * tan0;  // g·t_φ = v_t: ℓ = −d v_t
  branch_ = model::has_non_contact(p_) ? model::Branch::non_contact : model::Branch::loading;
  if (branch_ == model::Branch::loading) {
    touched_ = true;
    if (p_.viscous.on) gamma_si_ = model::damping_at(p_, s_.pair, sc_.v0);
    contact_from_ = 0.0;
  }
  configure(true);
  event(branch_ == model::Branch::loading ? model::EventKind::contact_start : model::EventKind::enter_range);
  mode_event();
  // Capture is decided from the dynamics after every step (try_capture); a pair still together
  // after kMaxPeriods periods of the k1 oscillator without that proof is an error, not `stuck`.
  const double t_limit = std::fmin(o_.max_time_periods, kMaxPeriods) * 2.0 * M_PI;
  std::vector<double> ga;
  while (!done_) {
    if (t_ > t_limit || static_cast<long>(r_.events.size()) > kMaxEvents)
      throw std::runtime_error(
          "rigid_body: the pair did not separate within 1e4 periods 2 pi sqrt(m*/k1) (or 1e6 events) and no "
          "capture was proven (the energy bound of docs/oblique.md \"Capture\" never held); a time-out is an "
          "error, not a `stuck` result");
    step(t_limit, ga);
    if (!done_ && try_capture(entered_)) return r_;
  }
  finish();
  return r_;
}

}  // namespace detail::rigid
}  // namespace luding::integrate
