// Committing the rigid_body engine's events (the switching table's history, the tangential
// mode) and closing its result in the first-contact and separation frames (docs/oblique.md §1).
#include <cmath>
#include <vector>

#include "model/damping.hpp"
#include "model/law.hpp"
#include "rigid_body_run.hpp"

namespace luding::integrate {
namespace detail::rigid {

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

}  // namespace detail::rigid

model::CollisionResult collide_rigid_body(const model::LawParams& p, const model::Scene& s, const GslOptions& o) {
  detail::silence_gsl_errors();
  detail::rigid::Run run(p, s, o);
  return run.run();
}

}  // namespace luding::integrate
