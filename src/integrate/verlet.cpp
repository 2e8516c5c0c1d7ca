// Fixed-step velocity Verlet as DEM codes run it (docs/integrator.md "Verlet"), MercuryDPM's
// order: half kick, drift, force from the new position and the HALF-STEP velocity in the
// dashpot, half kick. model::hysteretic_force commits the history once per step, so the
// adhesive_reset convention (fixed_k2 included) is applied per step, as LIGGGHTS/MercuryDPM/Yade do.
#include <cmath>
#include <stdexcept>
#include <string>

#include "collide.hpp"
#include "model/check.hpp"
#include "model/damping.hpp"
#include "model/law.hpp"
#include "model/switching.hpp"
#include "model/time_step.hpp"
#include "model/trap.hpp"
#include "outcome.hpp"

namespace luding::integrate {

namespace {
using model::Branch;
using model::EventKind;

class Verlet {
 public:
  Verlet(const model::LawParams& p, const model::Scene& s, const VerletOptions& o);
  model::CollisionResult run(IntegrateReport& report);

 private:
  bool step();  // true when finished
  double damping(double v);
  Branch branch_at(const model::HysteresisResult& r, double x) const;
  double crossing_time(double level) const { return t_ + dt_ * (level - x_) / (x1_ - x_); }
  void events(Branch from, Branch to, double v_half);
  bool decide(Branch from, double v_half);
  bool trapped(Branch from, bool turned, double v_half, double gamma, detail::Capture& c) const;
  double rest_point(Branch from, double gamma) const;
  void stuck(detail::Capture c);

  const model::LawParams& p_;
  const model::Scene& s_;
  VerletOptions o_;
  detail::Recorder rec_;
  double m_, dt_, level_, trap_tol_;
  bool range_;
  double t_ = 0.0, x_ = 0.0, v_ = 0.0, f_ = 0.0, fh_ = 0.0, x1_ = 0.0, v1_ = 0.0, f1_ = 0.0;
  double gamma_ = 0.0, v_half_prev_ = 0.0;
  bool touched_ = false, done_ = false;
  model::History h_;
  Branch b_ = Branch::loading;
  detail::Work work_;
  long steps_ = 0;
};

Verlet::Verlet(const model::LawParams& p, const model::Scene& s, const VerletOptions& o)
    : p_(p), s_(s), o_(o), rec_(p, s, o.record_trajectory, "verlet") {
  if (!s.head_on()) throw std::invalid_argument("collide_verlet: head-on impacts only (angle_deg = 0)");
  if (const char* why = model::law_violation(p)) throw std::invalid_argument(std::string("collide_verlet: ") + why);
  if (const char* why = model::scene_violation(s)) throw std::invalid_argument(std::string("collide_verlet: ") + why);
  m_ = s.pair.m_eff;
  dt_ = model::fixed_step(o.dt, o.steps_per_period, m_, p.kp);  // MercuryDPM: t_c/50 on kp
  if (!(dt_ > 0.0 && std::isfinite(dt_)) || o.max_steps <= 0)
    throw std::invalid_argument("collide_verlet: needs dt > 0 (or steps_per_period > 0), max_steps > 0");
  range_ = model::has_non_contact(p);
  level_ = model::start_level(p);
  // A captured orbit is only known to the discrete energy error of the scheme, O((ω dt)²).
  const double w_dt = std::sqrt(p.kp / m_) * dt_;
  trap_tol_ = std::fmax(detail::kTrapRelTol, w_dt * w_dt);
  gamma_ = p.gamma_n;
}

double Verlet::damping(double v) {
  if (p_.viscous.on && p_.conv.stokes == model::StokesMode::local) return model::damping_at(p_, s_.pair, std::fabs(v));
  return gamma_;
}

Branch Verlet::branch_at(const model::HysteresisResult& r, double x) const {
  return x > 0.0 ? r.branch : model::branch_outside(p_, x);
}

model::CollisionResult Verlet::run(IntegrateReport& report) {
  x_ = level_;
  v_ = v_half_prev_ = s_.approach_speed;
  b_ = range_ ? Branch::non_contact : Branch::loading;
  if (!range_) touched_ = true;  // eq. (11) impact: γ from the approach speed
  if (!range_ && p_.viscous.on) gamma_ = model::damping_at(p_, s_.pair, v_);
  rec_.event(0.0, range_ ? EventKind::enter_range : EventKind::contact_start, b_, x_, 0.0);
  while (!step()) {
  }
  model::CollisionResult& r = rec_.result();
  r.solver.steps = steps_;
  r.solver.rhs_evaluations = steps_;
  r.solver.events = static_cast<long>(r.events.size());
  report.energy_left = rec_.energy_left();
  return std::move(r);
}

bool Verlet::step() {
  if (++steps_ > o_.max_steps)
    throw std::runtime_error("collide_verlet: max_steps = " + std::to_string(o_.max_steps) + " reached on branch " +
                             model::branch_name(b_) + " (t = " + std::to_string(t_) + " s) without exit or capture");
  const double v_half = v_ - 0.5 * dt_ * f_ / m_;
  x1_ = x_ + dt_ * v_half;
  if (x1_ > 0.0 && !touched_) {
    touched_ = true;
    if (p_.viscous.on) gamma_ = model::damping_at(p_, s_.pair, std::fabs(v_half));
  }
  const model::HysteresisResult r = model::hysteretic_force(p_, h_, x1_);
  const double gamma = damping(v_half);
  h_ = r.next;  // the per-step history commit of DEM codes
  f1_ = model::total_normal_force(p_, r.force, x1_, v_half, gamma);
  v1_ = v_half - 0.5 * dt_ * f1_ / m_;
  const double fh1 = x1_ > 0.0 ? r.force : 0.0;
  work_.plastic += 0.5 * (fh_ + fh1) * (x1_ - x_);  // trapezoidal ∫ f_hys dδ
  const double cons = x1_ > 0.0 ? p_.f0 : model::non_contact_force(p_, x1_);
  work_.viscous += (f1_ - fh1 - cons) * v_half * dt_;  // dashpot force × half-step velocity
  const Branch from = b_;
  b_ = branch_at(r, x1_);
  events(from, b_, v_half);
  rec_.observe(x1_, f1_);
  rec_.sample(t_ + dt_, x1_, v1_, f1_, b_);
  const bool finished = done_ || decide(from, v_half);
  v_half_prev_ = v_half;
  t_ += dt_;
  x_ = x1_;
  v_ = v1_;
  f_ = f1_;
  fh_ = fh1;
  return finished;
}

// Events of one step; contact and range crossings interpolated linearly inside it (O(dt²)).
void Verlet::events(Branch from, Branch to, double v_half) {
  const bool was_in = model::in_contact(from), is_in = model::in_contact(to);
  if (!was_in && is_in) rec_.event(crossing_time(0.0), EventKind::contact_start, to, 0.0, f1_);
  if (was_in && !is_in) rec_.event(crossing_time(0.0), EventKind::separation, to, 0.0, f1_);
  if (range_ && x1_ <= -p_.delta_c && x_ > -p_.delta_c) {
    const double ts = crossing_time(-p_.delta_c);
    rec_.event(ts, EventKind::leave_range, Branch::separated, -p_.delta_c, 0.0);
    rec_.finish_exit(ts, std::fabs(v1_), NAN, work_);
    done_ = true;
    return;
  }
  if (!range_ && was_in && !is_in) {
    rec_.finish_exit(t_ + dt_, std::fabs(v1_), NAN, work_);
    done_ = true;
    return;
  }
  if (!was_in || !is_in) return;
  const bool turned = (v_half_prev_ > 0.0) != (v_half > 0.0);
  if (from == Branch::loading && to == Branch::unloading) {
    rec_.event(t_ + dt_, EventKind::peak, to, x1_, f1_);
    rec_.peak(h_);
  } else if (from == Branch::plastic_limit && to == from && turned && v_half < 0.0) {
    rec_.event(t_ + dt_, EventKind::peak, to, x1_, f1_);
    rec_.peak(h_);
  } else if (from != to) {
    rec_.event(t_ + dt_, EventKind::branch_change, to, x1_, f1_);
  } else if (to == Branch::unloading && turned) {
    rec_.event(t_ + dt_, EventKind::turning_point, to, x1_, f1_);
  }
}

// Capture, decided as in the GSL loop (at line entries and turning points, creeping overdamped
// branches, the damped dent), with the tolerance of the discrete orbit.
bool Verlet::decide(Branch from, double v_half) {
  const double gamma = damping(v_half);
  const bool turned = (v_half_prev_ > 0.0) != (v_half > 0.0);
  detail::Capture c;
  if (trapped(from, turned, v_half, gamma, c)) {
    stuck(c);
    return true;
  }
  c.rest = rest_point(from, gamma);
  if (!std::isfinite(c.rest)) return false;
  stuck(c);
  return true;
}

// Orbits: on a line at its entries and turning points; through the adhesive branch (reset none)
// at a turn below the line.
bool Verlet::trapped(Branch from, bool turned, double v_half, double gamma, detail::Capture& c) const {
  const bool line = b_ == Branch::unloading || b_ == Branch::plastic_limit;
  if (line && (from != b_ || turned)) {
    const model::Trap tr = model::trap_on_line(p_, h_, b_, x1_, v1_, m_, gamma, trap_tol_);
    c.orbit = tr.trapped && !std::isfinite(tr.rest);
    c.low = tr.low;
    c.high = tr.high;
    c.rest = tr.rest;
    return tr.trapped;
  }
  const bool below = b_ == Branch::adhesive || b_ == Branch::free;
  if (!(below && turned && v_half > 0.0)) return false;
  const model::Trap a = model::trap_through_adhesion(p_, h_, x1_, gamma, trap_tol_);
  c.through_adhesion = a.trapped;
  c.orbit = a.trapped && !std::isfinite(a.rest);
  c.low = x1_;
  c.high = a.high;
  c.rest = a.rest;
  return a.trapped;
}

// Rest: an overdamped creep, a damped motion that has died out, the damped dent (GSL loop alike).
// Undamped (γ = 0) neither exists — creep_rest needs γ² ≥ 4 m* k with k > 0, converged_rest
// needs γ > 0 — so both are skipped: they were ~30 % of an undamped step (callgrind).
double Verlet::rest_point(Branch from, double gamma) const {
  if (gamma > 0.0) {
    double rest = detail::creep_rest(p_, h_, b_, m_, gamma, x1_, v1_);
    if (std::isfinite(rest)) return rest;
    rest = detail::converged_rest(p_, h_, b_, m_, gamma, x1_, v1_, trap_tol_);
    if (std::isfinite(rest) && b_ != Branch::loading)
      rest = model::trap_on_line(p_, h_, b_, x1_, v1_, m_, gamma, trap_tol_).rest;
    if (std::isfinite(rest)) return rest;
  }
  if (b_ == Branch::free && from != b_ && p_.f0 == 0.0 && !model::clipping(p_)) {
    const double dist = detail::dent_stopping_distance(p_, s_.pair, std::fabs(v1_), gamma);
    if (dist <= x1_) return x1_ - dist;
  }
  return NAN;
}

void Verlet::stuck(detail::Capture c) {
  if (b_ == Branch::loading && std::isfinite(c.rest)) {  // δmax → δeq: the line of the rest point
    h_.delta_max = c.rest;
    rec_.peak(h_);
  }
  c.branch = b_;
  c.h = h_;
  c.delta = x1_;
  c.rate = v1_;
  c.force = f1_;
  rec_.finish_stuck(t_ + dt_, c, work_);
}

}  // namespace

model::CollisionResult collide_verlet(const model::LawParams& p, const model::Scene& s, const VerletOptions& o,
                                      IntegrateReport& report) {
  Verlet v(p, s, o);
  return v.run(report);
}

model::CollisionResult collide_verlet(const model::LawParams& p, const model::Scene& s, const VerletOptions& o) {
  IntegrateReport unused;
  return collide_verlet(p, s, o, unused);
}

}  // namespace luding::integrate
