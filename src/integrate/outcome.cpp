#include "outcome.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "gsl_handles.hpp"
#include "model/damping.hpp"
#include "model/energy.hpp"
#include "model/law.hpp"

namespace luding::integrate::detail {

Recorder::Recorder(const model::LawParams& p, const model::Scene& s, bool trajectory, const char* method)
    : p_(p), s_(s), trajectory_(trajectory), ledger_(1.0, method) {
  ledger_.observe(0.0, 0.0);  // the maxima of these engines start at 0 (no contact: 0)
}

void Recorder::event(double t, model::EventKind k, model::Branch b, double overlap, double force) {
  ledger_.event({t, k, b, overlap, force});
  if (k == model::EventKind::contact_start) contact_since_ = t;
  if (k == model::EventKind::separation) contact_time_ += t - contact_since_;
  observe(overlap, force);
}

void Recorder::sample(double t, double overlap, double rate, double force, model::Branch b) {
  if (trajectory_) ledger_.result().trajectory.push_back({t, overlap, rate, force, b});
}

void Recorder::sample(double t, double overlap, double rate, double force, model::Branch b,
                      const model::TangentialSample& tangential) {
  if (!trajectory_) return;
  ledger_.result().trajectory.push_back({t, overlap, rate, force, b});
  ledger_.result().tangential_trajectory.push_back(tangential);
}

void Recorder::observe(double overlap, double force) { ledger_.observe(overlap, force); }

void Recorder::peak(const model::History& after) {
  ledger_.residual(model::unloading_line(p_, after.delta_max).delta0);
}

// fixed_normal: the normal never turns, so the frame at separation is the first contact's
// (normal_turn_deg = 0). The normal n = ẑ, t = x̂ (model/oblique.hpp); the centres move in with
// g = (u_in, v0) and no spin, and the tangential impulse J changes g·t by J/m* and R_i ω_i + R_j ω_j
// by Σ R²/I J = (1/m_t − 1/m*) J (eq. 12), so u_out = u_in + J/m_t.
void Recorder::fixed_normal_frame(model::CollisionResult& r, double v0, double exit_speed, double u_in,
                                  double impulse) const {
  const double m = s_.pair.m_eff, mt = s_.tangential.m_t;
  const model::RelativeMotion in{{u_in, v0}, 0.0};
  const model::RelativeMotion out{{u_in + impulse / m, -exit_speed}, (1.0 / mt - 1.0 / m) * impulse};
  r.separation = model::frame_outcome(in, out, {0.0, 1.0});
  r.rebound_angle_deg = r.separation.rebound_angle_deg;
  r.normal_turn_deg = 0.0;
}

void Recorder::finish_exit(double, double exit_speed, double u_out, const Work& w) {
  const double m = s_.pair.m_eff, v0 = s_.approach_speed;
  double impact = 0.5 * m * v0 * v0, rebound = 0.5 * m * exit_speed * exit_speed;
  if (!s_.head_on()) {
    // Tangential work changes ½ m_t u² exactly (d/dt(½ m* v_t² + ½ Σ I ω²) = F_t u).
    model::CollisionResult& r = ledger_.result();
    const double mt = s_.tangential.m_t, u_in = s_.tangential_speed();
    const double impulse = mt * (u_out - u_in);
    r.restitution_tangential = -u_out / u_in;
    r.spin_out_i = s_.tangential.lever_i * impulse;
    r.spin_out_j = s_.tangential.lever_j * impulse;
    fixed_normal_frame(r, v0, exit_speed, u_in, impulse);
    impact += 0.5 * mt * u_in * u_in;
    rebound += 0.5 * mt * u_out * u_out;
  }
  ledger_.exit(exit_speed / v0, exit_speed, contact_time_, impact, rebound, w);
}

namespace {
using model::conservative_potential;

// f_hys along the capture branch, its potential Φ (f_hys = dΦ/dδ) and the elastic energy a
// state keeps, ½ f_hys²/k2 (what unloading along its k2 line would give back).
struct BranchEnergy {
  const model::LawParams& p;
  const Capture& c;
  model::Line line() const {
    const bool beyond = c.branch == model::Branch::plastic_limit || c.h.delta_max >= model::delta_star(p);
    const bool core = p.conv.above_plastic_limit == model::AbovePlasticLimit::kp_line && beyond;
    return model::unloading_line(p, core ? model::delta_star(p) : c.h.delta_max);
  }
  double below() const { return c.through_adhesion ? model::delta_min(p, line()) : -INFINITY; }
  double f(double d) const {
    if (c.branch == model::Branch::loading) return p.k1 * d;
    if (c.branch == model::Branch::free && !c.through_adhesion) return 0.0;
    const model::Line l = line();
    return d >= below() ? l.k2 * (d - l.delta0) : -p.kc * d;
  }
  double potential(double d) const {
    if (c.branch == model::Branch::loading) return 0.5 * p.k1 * d * d;
    if (c.branch == model::Branch::free && !c.through_adhesion) return 0.0;
    const model::Line l = line();
    const double m = std::fmax(d, below());  // the line part, then −kc δ below δmin (reset none)
    return 0.5 * l.k2 * (m - l.delta0) * (m - l.delta0) + (d < m ? 0.5 * p.kc * (m * m - d * d) : 0.0);
  }
  double stored(double d) const {
    if (c.through_adhesion) return potential(d);
    if (c.branch == model::Branch::free) return 0.0;
    const double k2 = c.branch == model::Branch::loading ? model::unloading_line(p, d).k2 : line().k2;
    return 0.5 * f(d) * f(d) / k2;
  }
};
}  // namespace

void Recorder::finish_stuck(double t, const Capture& c, const Work& w) {
  const double m = s_.pair.m_eff, v0 = s_.approach_speed;
  const BranchEnergy be{p_, c};
  const bool rest = std::isfinite(c.rest);
  const double end = rest ? c.rest : c.delta, v_end = rest ? 0.0 : c.rate;
  // The tail to rest (all on the capture branch): hysteretic work Φ(end) − Φ(δ), the rest of
  // the mechanical energy goes to the damping.
  const double tail_p = be.potential(end) - be.potential(c.delta);
  const double tail_v = 0.5 * m * (c.rate * c.rate - v_end * v_end) - tail_p + conservative_potential(p_, c.delta) -
                        conservative_potential(p_, end);
  const model::Kept kept{0.5 * m * v_end * v_end, be.stored(end), conservative_potential(p_, end), c.tangential_kinetic,
                         c.tangential_spring};
  double impact = 0.5 * m * v0 * v0;
  if (!s_.head_on()) {
    const double u_in = s_.tangential_speed();
    impact += 0.5 * s_.tangential.m_t * u_in * u_in;
  }
  ledger_.capture(impact, {w.plastic + tail_p, w.viscous + tail_v, w.friction}, kept, {c.orbit, c.low, c.high, c.rest});
  event(t, model::EventKind::stuck, c.branch, c.delta, c.force);
  if (std::isfinite(c.high)) observe(c.high, be.f(c.high) + p_.f0);  // an orbit's top is to come
}

double creep_rest(const model::LawParams& p, const model::History& h, model::Branch b, double m, double gamma,
                  double delta, double rate) {
  if (!model::in_contact(b) || b == model::Branch::free) return NAN;
  const model::LinearForce lf = model::branch_force(p, h, b, gamma);
  const double disc = lf.gamma * lf.gamma - 4.0 * m * lf.k;
  if (!(lf.k > 0.0) || disc < 0.0) return NAN;
  const double eq = -lf.c / lf.k, s2 = (-lf.gamma - std::sqrt(disc)) / (2.0 * m);
  // δ − δeq = A e^{s1 t} + B e^{s2 t}: δ' has a zero ahead iff it has the sign of
  // A ∝ δ' − s2 (δ − δeq) (the bracket of δ' moves monotonically from δ' to s1 A).
  if (rate * (rate - s2 * (delta - eq)) > 0.0) return NAN;
  const model::Guards gs = model::guards(p, h, b);
  for (int i = 0; i < gs.count; ++i) {
    const model::Guard& g = gs.list[i];
    if (g.kind == model::Switch::turning) continue;
    if (g.kind == model::Switch::force_zero) return NAN;
    const double now = model::switch_value(p, h, g.kind, delta, rate, gamma);
    const double there = model::switch_value(p, h, g.kind, eq, 0.0, gamma);
    if (g.direction * now < 0.0 && g.direction * there > 0.0) return NAN;
  }
  return eq;
}

double converged_rest(const model::LawParams& p, const model::History& h, model::Branch b, double m, double gamma,
                      double delta, double rate, double rel_tol) {
  if (!model::in_contact(b) || b == model::Branch::free) return NAN;
  const model::LinearForce lf = model::branch_force(p, h, b, gamma);
  if (!(lf.k > 0.0) || !(lf.gamma > 0.0)) return NAN;
  const double eq = -lf.c / lf.k, dx = delta - eq;
  const double amp = std::sqrt(dx * dx + m * rate * rate / lf.k);
  return amp <= rel_tol * std::fabs(eq) ? eq : NAN;
}

namespace {
struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
};
struct DentIntegrand {
  const model::LawParams* p;
  model::Pair pair;
};
double inverse_damping(double v, void* params) {
  const auto* d = static_cast<const DentIntegrand*>(params);
  return 1.0 / model::damping_at(*d->p, d->pair, v);  // γ > 0 on [0, speed]: no throw, finite
}
}  // namespace

double dent_stopping_distance(const model::LawParams& p, const model::Pair& pair, double speed, double gamma_const) {
  if (speed == 0.0) return 0.0;
  if (!(p.viscous.on && p.conv.stokes == model::StokesMode::local))
    return gamma_const > 0.0 ? pair.m_eff * speed / gamma_const : INFINITY;
  constexpr size_t kIntervals = 200;
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> ws(gsl_integration_workspace_alloc(kIntervals));
  if (!ws) throw std::runtime_error("GSL: cannot allocate an integration workspace");
  DentIntegrand data{&p, pair};
  gsl_function f{inverse_damping, &data};
  double value = 0.0, error = 0.0;
  const int st = gsl_integration_qags(&f, 0.0, speed, 0.0, 1e-12, kIntervals, ws.get(), &value, &error);
  if (st != GSL_SUCCESS && st != GSL_EROUND) throw_gsl("integration_qags", st, "dent stopping distance");
  return pair.m_eff * value;
}

}  // namespace luding::integrate::detail
