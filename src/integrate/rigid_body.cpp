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
#include "model/scaling.hpp"
#include "rigid_body.hpp"

namespace luding::integrate {

namespace detail::rigid {
namespace {

constexpr double kCapFraction = 0.25;  // a step spans at most this part of the fastest half period
constexpr long kMaxEvents = 1000000;   // a chattering pair beyond this is refused, not run forever
constexpr double kMaxPeriods = 1e4;    // the time limit in periods of the k1 oscillator (run())
constexpr double kPhi0 = -M_PI / 2;    // n0 = (0, −1): body i above body j (or the wall)

struct Guard {
  bool normal = true;
  model::Guard g;                     // normal guard
  TSwitch tk = TSwitch::stick_plus;   // tangential guard
  int direction = 1;
};

class Run {
 public:
  Run(const model::LawParams& p, const model::Scene& s, const GslOptions& o);
  ~Run() { gsl_odeiv2_step_free(locate_); }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  model::CollisionResult run();

 private:
  static int gsl_rhs(double, const double y[], double f[], void* self) {
    auto* r = static_cast<Run*>(self);
    ++r->rhs_count_;
    rhs(r->m_, y, f);
    return GSL_SUCCESS;
  }
  void configure(bool decide);
  void arm();
  double value(const Guard& g, const double* y) const;
  double delta_si(const double* y) const { return y[DEL] * sc_.D; }
  double force_si(const double* y) const { return normal_force(m_, y) * sc_.force_unit(); }
  bool crossed(const Guard& g, double a, double b) const {
    return g.direction > 0 ? (a < 0.0 && b >= 0.0) : (a > 0.0 && b <= 0.0);
  }
  double locate(const Guard& g, double ga, const double* ya, double h, double* out);
  void apply(const Guard& g);
  void mode_event() {
    if (mode_changed_) event(m_.mode == Mode::slip ? model::EventKind::slip : model::EventKind::stick);
  }
  void apply_simultaneous(const std::vector<Guard>& before, const std::vector<double>& ga, Guard first);
  void event(model::EventKind k);
  void sample();
  void finish();
  model::RelativeMotion motion(const double* y) const;
  double kinetic(const double* y) const;

  const model::LawParams& p_;
  const model::Scene& s_;
  GslOptions o_;
  model::Scaling sc_;
  Model m_;
  gsl_odeiv2_system sys_;
  gsl_odeiv2_driver* drv_ = nullptr;
  gsl_odeiv2_step* locate_ = nullptr;  // rk8pd, one step from a saved state
  model::History hist_;
  model::Branch branch_ = model::Branch::separated;
  double gamma_si_ = 0.0, t_ = 0.0, h_ = 1e-2, cap_ = 1.0, contact_from_ = NAN;
  double y_[kDim] = {};
  std::vector<Guard> armed_;
  long rhs_count_ = 0, steps_ = 0;
  bool touched_ = false, done_ = false, mode_changed_ = false;
  model::CollisionResult r_;
};

void need(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("rigid_body: " + what);
}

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
  sys_ = {&Run::gsl_rhs, nullptr, kDim, this};
  drv_ = pooled_driver(0, &sys_, stepper_type(o.stepper), h_, o.abs_tol, o.rel_tol);
  locate_ = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, kDim);
  if (!locate_) throw std::runtime_error("GSL: cannot allocate the rigid_body locating stepper");
  gamma_si_ = p.gamma_n;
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


void Run::event(model::EventKind k) {
  r_.events.push_back({t_ * sc_.T, k, branch_, delta_si(y_), force_si(y_)});
  sample();
}

void Run::sample() {
  if (!o_.record_trajectory) return;
  r_.trajectory.push_back({t_ * sc_.T, delta_si(y_), y_[VEL] * sc_.v0, force_si(y_), branch_});
  if (s_.head_on()) return;
  const double xi = m_.mode == Mode::off ? 0.0 : y_[XI];
  r_.tangential_trajectory.push_back(
      {xi * sc_.D, slip_velocity(m_, y_) * sc_.v0, tangential_force(m_, y_) * sc_.force_unit()});
}

void Run::apply(const Guard& g) {
  if (!g.normal) {
    const int forbid = g.tk == TSwitch::slip_end ? m_.s : 0;
    const Mode before = m_.mode;
    const int s_before = m_.s;
    decide_mode(m_, y_, forbid);
    if (m_.mode != Mode::slip) m_.s = 0;
    configure(false);
    mode_changed_ = m_.mode != before || m_.s != s_before;
    mode_event();
    return;
  }
  const model::Branch from = branch_;
  const model::EventKind kind = model::event_of(g.g, from);
  hist_ = model::commit(p_, hist_, from, g.g, delta_si(y_));
  branch_ = g.g.next;
  if (kind == model::EventKind::peak) r_.residual_overlap = model::unloading_line(p_, hist_.delta_max).delta0;
  if (kind == model::EventKind::contact_start && !touched_) {
    touched_ = true;  // eq. (11) `impact`: St frozen at the normal speed of first touch
    if (p_.viscous.on) gamma_si_ = model::damping_at(p_, s_.pair, std::fabs(y_[VEL]) * sc_.v0);
  }
  if (kind == model::EventKind::contact_start) contact_from_ = t_;
  if (kind == model::EventKind::separation) {
    r_.contact_time = (std::isnan(r_.contact_time) ? 0.0 : r_.contact_time) + (t_ - contact_from_) * sc_.T;
    m_.mode = Mode::off;
  }
  configure(true);
  event(kind);
  mode_event();
  done_ = branch_ == model::Branch::separated;
}

bool same(const Guard& a, const Guard& b) {
  return a.normal == b.normal && a.direction == b.direction &&
         (a.normal ? (a.g.kind == b.g.kind && a.g.next == b.g.next) : a.tk == b.tk);
}

// Guards still armed after an event that had also crossed since the step's start (two switches
// within the location's resolution, e.g. A = 0 next to δmin with little damping) fire now: the
// next step starts past their zero and would never see the crossing.
void Run::apply_simultaneous(const std::vector<Guard>& before, const std::vector<double>& ga, Guard first) {
  std::vector<Guard> done{first};  // each switch fires once per step
  auto fired_already = [&](const Guard& g) {
    for (const Guard& d : done)
      if (same(d, g)) return true;
    return false;
  };
  for (int round = 0; round < model::kSwitchCount + 4 && !done_; ++round) {
    bool fired = false;
    for (std::size_t i = 0; i < armed_.size() && !fired; ++i)
      for (std::size_t j = 0; j < before.size() && !fired; ++j)
        if (same(armed_[i], before[j]) && !fired_already(armed_[i]) &&
            crossed(armed_[i], ga[j], value(armed_[i], y_))) {
          const Guard g = armed_[i];
          done.push_back(g);
          apply(g);
          fired = true;
        }
    if (!fired) return;
  }
}

model::RelativeMotion Run::motion(const double* y) const {
  const double phi = m_.wall ? kPhi0 : y[PHI];
  const model::Vec2 n{std::cos(phi), std::sin(phi)}, tp{-std::sin(phi), std::cos(phi)};
  return {y[VEL] * n + tangential_speed(m_, y) * tp, m_.Ri * y[WI] + (m_.wall ? 0.0 : m_.Rj * y[WJ])};
}

double Run::kinetic(const double* y) const {
  const double w = tangential_speed(m_, y);
  double e = 0.5 * (y[VEL] * y[VEL] + w * w) + 0.5 * m_.Ii * y[WI] * y[WI];
  if (!m_.wall) e += 0.5 * m_.Ij * y[WJ] * y[WJ];
  return e;
}

void Run::finish() {
  const double tan0 = std::tan(s_.angle_deg * M_PI / 180.0);
  const model::Vec2 n0{std::cos(kPhi0), std::sin(kPhi0)}, t0{-std::sin(kPhi0), std::cos(kPhi0)};
  const model::RelativeMotion in{n0 + tan0 * t0, 0.0}, out = motion(y_);
  const double phi = m_.wall ? kPhi0 : y_[PHI];
  const model::Vec2 n1{std::cos(phi), std::sin(phi)};
  const model::FrameOutcome first = model::frame_outcome(in, out, n0);
  r_.restitution = first.restitution;
  r_.exit_velocity = std::fabs(y_[VEL]) * sc_.v0;
  if (!s_.head_on()) {
    r_.restitution_tangential = first.restitution_tangential;
    r_.rebound_angle_deg = first.rebound_angle_deg;
    r_.separation = model::frame_outcome(in, out, n1);
    r_.normal_turn_deg = model::turn_deg(n0, n1);
    // The fixed_normal convention (docs/integrator.md §5): a positive spin moves the body's contact
    // point along the incoming u, i.e. −ω_y here (u_s = g·t_φ − R ω, u_in along +t_φ).
    r_.spin_out_i = -y_[WI] / sc_.T;
    r_.spin_out_j = m_.wall ? 0.0 : -y_[WJ] / sc_.T;
  }
  const double u = sc_.energy_unit();
  r_.energy.impact = 0.5 * (1.0 + tan0 * tan0) * u;
  r_.energy.rebound = kinetic(y_) * u;
  r_.energy.plastic = y_[WC] * u;
  r_.energy.viscous = y_[WV] * u;
  r_.energy.friction = y_[WF] * u;
  r_.solver = {stepper_name(o_.stepper), steps_, rhs_count_, static_cast<long>(r_.events.size())};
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
  // No capture rule here: a pair still together after kMaxPeriods periods of the k1 oscillator is
  // an error (a captured pair would otherwise orbit for max_time_periods, minutes of steps).
  const double t_limit = std::fmin(o_.max_time_periods, kMaxPeriods) * 2.0 * M_PI;
  std::vector<double> ga;
  while (!done_) {
    if (t_ > t_limit || static_cast<long>(r_.events.size()) > kMaxEvents)
      throw std::runtime_error(
          "rigid_body: the pair did not separate within 1e4 periods 2 pi sqrt(m*/k1) (or 1e6 events); this engine "
          "has no capture rule, so a captured pair is an error, not a `stuck` result (docs/oblique.md)");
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
      continue;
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
  finish();
  return r_;
}

}  // namespace
}  // namespace detail::rigid

model::CollisionResult collide_rigid_body(const model::LawParams& p, const model::Scene& s, const GslOptions& o) {
  detail::silence_gsl_errors();
  detail::rigid::Run run(p, s, o);
  return run.run();
}

}  // namespace luding::integrate
