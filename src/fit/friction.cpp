#include "friction.hpp"

#include <cmath>

namespace luding::fit {

Quantity quantity_of(Oblique q) {
  switch (q) {
    case Oblique::restitution: return Quantity::restitution;
    case Oblique::restitution_tangential: return Quantity::restitution_tangential;
    case Oblique::rebound_angle: return Quantity::rebound_angle;
  }
  return Quantity::restitution;
}

namespace {
model::Scene at_angle(model::Scene s, double normal_speed, double angle_deg) {
  s.approach_speed = normal_speed;
  s.angle_deg = angle_deg;
  return s;
}
}  // namespace

ObliqueTarget::ObliqueTarget(Oblique q, int index, double normal_speed, double angle_deg, double value, double sigma,
                             const model::Scene& scene, engine::SolverConfig solver)
    : Residual(Datum{quantity_of(q), index, value, sigma, Abscissa::angle_deg, angle_deg}),
      quantity_(q),
      scene_(at_angle(scene, normal_speed, angle_deg)),
      solver_(std::move(solver)) {
  solver_.record_trajectory = false;
}

model::CollisionResult ObliqueTarget::run(const model::LawParams& p) const {
  model::Scene s = scene_;
  s.tangential = tangential_of(p, scene_.tangential);
  return engine::collide(p, s, solver_);
}

double ObliqueTarget::model(const model::LawParams& p) const {
  const model::CollisionResult r = run(p);
  switch (quantity_) {
    case Oblique::restitution: return r.restitution;
    case Oblique::restitution_tangential: return r.stuck ? NAN : r.restitution_tangential;
    case Oblique::rebound_angle: return r.stuck ? NAN : r.rebound_angle_deg;
  }
  return NAN;
}

std::string ObliqueTarget::method(const model::LawParams& p) const {
  model::Scene s = scene_;
  s.tangential = tangential_of(p, scene_.tangential);
  return solver_.method.family == engine::MethodFamily::automatic ? engine::resolve_method(p, s, solver_)
                                                                  : engine::method_name(solver_.method);
}

// e_n ∈ [0, 1]; |e_t| ≤ 1 (the tangential force takes energy out of the contact-point motion, for
// fixed_normal exactly; a rigid_body normal may feed it, so this is the bound for the data checks
// only); the rebound angle lies within ±90° of the normal for a pair that separates.
std::pair<double, double> ObliqueTarget::attainable() const {
  switch (quantity_) {
    case Oblique::restitution: return {0.0, 1.0};
    case Oblique::restitution_tangential: return {-1.0, 1.0};
    case Oblique::rebound_angle: return {-90.0, 90.0};
  }
  return {0.0, 1.0};
}

}  // namespace luding::fit
