#include "targets.hpp"

#include <algorithm>
#include <limits>

#include "model/damping.hpp"

namespace luding::fit {

namespace {
Datum make_datum(Quantity target, int index, double value, double sigma, Abscissa x_name, double x) {
  return {target, index, value, sigma, x_name, x};
}
model::Scene head_on(const model::Pair& pair, double velocity) {
  model::Scene s;
  s.pair = pair;
  s.approach_speed = velocity;
  s.angle_deg = 0.0;
  return s;
}
}  // namespace

CollisionTarget::CollisionTarget(Datum d, const model::Pair& pair, engine::SolverConfig solver)
    : Residual(std::move(d)), scene_(head_on(pair, datum().abscissa)), solver_(std::move(solver)) {
  solver_.record_trajectory = false;
}

model::CollisionResult CollisionTarget::run(const model::LawParams& p) const {
  return engine::collide(p, scene_, solver_);
}

std::string CollisionTarget::method(const model::LawParams& p) const {
  return solver_.method.family == engine::MethodFamily::automatic ? engine::resolve_method(p, scene_, solver_)
                                                                  : engine::method_name(solver_.method);
}

RestitutionTarget::RestitutionTarget(int index, double velocity, double value, double sigma, const model::Pair& pair,
                                     const engine::SolverConfig& solver)
    : CollisionTarget(make_datum(Quantity::restitution, index, value, sigma, Abscissa::velocity, velocity), pair,
                      solver) {}

ContactTimeTarget::ContactTimeTarget(int index, double velocity, double value, double sigma, const model::Pair& pair,
                                     const engine::SolverConfig& solver)
    : CollisionTarget(make_datum(Quantity::contact_time, index, value, sigma, Abscissa::velocity, velocity), pair,
                      solver) {}

double ContactTimeTarget::model(const model::LawParams& p) const {
  const model::CollisionResult r = run(p);
  return r.stuck ? NAN : r.contact_time;
}

std::pair<double, double> ContactTimeTarget::attainable() const {
  return {0.0, std::numeric_limits<double>::infinity()};
}

PullOffTarget::PullOffTarget(int index, engine::Preload preload, double value, double sigma)
    : Residual(std::isnan(preload.force)
                   ? make_datum(Quantity::pull_off, index, value, sigma, Abscissa::preload_overlap, preload.overlap)
                   : make_datum(Quantity::pull_off, index, value, sigma, Abscissa::preload_force, preload.force)),
      preload_(preload) {}

double PullOffTarget::model(const model::LawParams& p) const { return engine::pull_off(p, preload_); }

std::pair<double, double> PullOffTarget::attainable() const { return {-std::numeric_limits<double>::infinity(), 0.0}; }

std::function<void(model::LawParams&)> derive_fixed(const FixedForms& forms, const model::Pair& pair,
                                                    const std::vector<Param>& fitted) {
  auto is_free = [&](Param q) { return std::find(fitted.begin(), fitted.end(), q) != fitted.end(); };
  const bool k1_free = is_free(Param::k1);
  const double kp_ratio = is_free(Param::kp) ? NAN : forms.kp_ratio;
  const double kc_ratio = is_free(Param::kc) ? NAN : forms.kc_ratio;
  const double e = is_free(Param::e) || is_free(Param::gamma_n) ? NAN : forms.restitution;
  const double m = pair.m_eff;
  if (!k1_free) return {};
  return [=](model::LawParams& p) {
    if (!std::isnan(kp_ratio)) p.kp = kp_ratio * p.k1;
    if (!std::isnan(kc_ratio)) p.kc = kc_ratio * p.k1;
    if (!std::isnan(e)) p.gamma_n = model::gamma_from_restitution(e, m, p.k1);  // eq. (10)
  };
}

}  // namespace luding::fit
