// Committing the rigid_body engine's events (the switching table's history, the tangential
// mode) and closing its result in the first-contact and separation frames (docs/oblique.md §1).
#include <cmath>
#include <vector>

#include "model/damping.hpp"
#include "model/energy.hpp"
#include "model/law.hpp"
#include "model/trap_energy.hpp"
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
  entered_ = true;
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

// Energy the tangential spring can give back to the bodies (scaled): ½ k_t ξ² sticking; sliding
// the spring sits on the cone, k_t |ξ| = F_C (γ_t = 0 there, proof_holds_), whatever ξ the
// state carries frozen meanwhile (decide_mode puts it there when the slip ends). μ = 0: the
// force is 0 in every mode, the spring never acts on the bodies.
double Run::spring_energy(const double* y) const {
  if (m_.mode == Mode::off || m_.mu == 0.0 || m_.kt == 0.0) return 0.0;
  if (m_.mode == Mode::stick) return 0.5 * m_.kt * y[XI] * y[XI];
  const double fc = m_.mu * coulomb_base(m_, y);
  return 0.5 * fc * fc / m_.kt;
}

// docs/oblique.md "Capture". On a wall the normal motion is the head-on one exactly (δ'' = −F_n,
// the guards read δ, δ' only): the head-on engines' trap_on_line with their grazing width and
// damped rest. Two spheres exchange energy with the orbit (−ℓ²/d³): on an un/reloading line
// E = ½ δ'² + U(δ) + E_other never grows (proof_holds_), so δ stays in {U ≤ E} and the pair is
// captured if that lies inside the line's ends (model::trap_with_energy). At μ = 0 ℓ is kept and
// the spins are idle: E_other = ½ ℓ²/d² − ½ ℓ²/S², the orbital energy above its least value in
// contact (d ≤ S while δ ≥ 0, and every line lies in δ > 0). Otherwise E_other is all the
// tangential, orbital, spin and spring energy. Sphere states are integrated with an energy
// exchange, so that bound must clear the ends by the integration accuracy (negative width).
// Checked after every step and at every line entry (where the head-on engines check).
bool Run::try_capture(bool at_entry) {
  if (branch_ != model::Branch::unloading && branch_ != model::Branch::plastic_limit) return false;
  const double delta = delta_si(y_), rate = y_[VEL] * sc_.v0, m = s_.pair.m_eff;
  model::Trap tr;
  if (s_.head_on() || m_.wall) {
    tr = model::trap_on_line(p_, hist_, branch_, delta, rate, m, m_.g * sc_.gamma_unit(), model::kTrapRelTol);
  } else {
    if (!proof_holds_) return false;
    double other = kinetic(y_) - 0.5 * y_[VEL] * y_[VEL] + spring_energy(y_);
    if (m_.mu == 0.0) {
      const double d = m_.S - y_[DEL];
      other = 0.5 * y_[ELL] * y_[ELL] * (1.0 / (d * d) - 1.0 / (m_.S * m_.S));
    }
    tr = model::trap_with_energy(p_, hist_, branch_, delta, rate, other * sc_.energy_unit(), m, -10.0 * o_.rel_tol);
  }
  if (!tr.trapped) return false;
  // Still compressing: only a line entry of an undamped head-on orbit (its top is observed) is
  // decided now, as the head-on engines decide; otherwise the check holds again past the turn.
  if (y_[VEL] > 0.0 && !(at_entry && !std::isfinite(tr.rest) && (s_.head_on() || m_.wall))) return false;
  finish_stuck(tr);
  return true;
}

// A capture closes as the head-on engines' (model::Ledger::capture): restitution, exit velocity
// 0, contact_time and the oblique outcome NaN (null), the energy the pair keeps in `left` (its
// line's stored elastic energy out of `plastic`, the spring's out of `friction`), a `stuck` event.
void Run::finish_stuck(const model::Trap& tr) {
  const double tan0 = std::tan(s_.angle_deg * M_PI / 180.0), u = sc_.energy_unit();
  const double delta = delta_si(y_);
  const double fh = m_.k * y_[DEL] + m_.c - m_.f0;  // f_hys = k2 (δ − δ0), scaled
  const double stored = 0.5 * fh * fh / m_.k, potential = model::conservative_potential(p_, delta) / u;
  const double spring = spring_energy(y_);
  r_.stuck = true;
  r_.energy.impact = 0.5 * (1.0 + tan0 * tan0) * u;
  r_.energy.rebound = 0.0;
  r_.energy.plastic = (y_[WC] - stored - potential) * u;
  r_.energy.friction = (y_[WF] - spring) * u;
  // A damped head-on (wall) capture's normal motion comes to rest at δeq (tr.rest): the tail keeps
  // `plastic` (the line is conservative up to its damping) and gives its normal energy above the
  // rest to `viscous`; the tangential motion and spring keep theirs (a wall's normal law does not
  // read them).
  const double now = kinetic(y_) + stored + potential + spring;
  double left = now;
  if (std::isfinite(tr.rest)) {
    const double fr = m_.k * tr.rest / sc_.D + m_.c - m_.f0;
    const double normal_now = 0.5 * y_[VEL] * y_[VEL] + stored + potential;
    left = now - normal_now + 0.5 * fr * fr / m_.k + model::conservative_potential(p_, tr.rest) / u;
  }
  r_.energy.viscous = (y_[WV] + now - left) * u;
  r_.energy.left = left * u;
  r_.orbit = !std::isfinite(tr.rest);
  if (r_.orbit) {
    r_.orbit_low = tr.low;
    r_.orbit_high = tr.high;
  }
  r_.rest_overlap = tr.rest;
  event(model::EventKind::stuck);
  // A head-on (or wall) undamped orbit reaches its top, as the other engines observe it; the
  // bound of two spheres need not be reached.
  if ((s_.head_on() || m_.wall) && r_.orbit) {
    r_.max_overlap = std::fmax(r_.max_overlap, tr.high);
    r_.max_force = std::fmax(r_.max_force, (m_.k * tr.high / sc_.D + m_.c) * sc_.force_unit());
  }
  r_.solver = {stepper_name(o_.stepper), steps_, rhs_count_, static_cast<long>(r_.events.size())};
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
