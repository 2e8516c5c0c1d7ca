#include "friction_problem.hpp"

#include <memory>

#include "dem.hpp"
#include "fit/friction.hpp"

namespace luding::io {

namespace {
fit::Oblique quantity_of(const std::string& q) {
  if (q == "restitution_tangential") return fit::Oblique::restitution_tangential;
  if (q == "rebound_angle") return fit::Oblique::rebound_angle;
  return fit::Oblique::restitution;
}
}  // namespace

void add_oblique_residuals(const Target& t, fit::Problem& p) {
  model::Scene scene = t.c.scene;  // bodies, inertia, kinematics; speed and angle per datum
  scene.pair = t.c.pair;
  for (const ObliqueDatum& d : t.oblique) {
    auto make = [&](const engine::SolverConfig& s) {
      return std::make_shared<fit::ObliqueTarget>(quantity_of(d.quantity), d.index, d.normal_speed, d.angle_deg,
                                                  d.value, d.sigma, scene, s);
    };
    p.residuals.push_back(make(t.c.solver));  // the case's engine: a replay with case.dem (dt-aware)
    if (t.c.dem.on) p.continuum.push_back(make(continuum(t.c.solver)));
  }
}

}  // namespace luding::io
