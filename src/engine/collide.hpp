#pragma once
// One two-body collision by the engine the case asks for (docs/architecture.md):
// `exact` (analytic/), `verlet` (integrate/, DEM baseline) or a GSL stepper (integrate/);
// `auto` takes the exact solver where the scene allows it and the default GSL stepper otherwise.
#include <string>
#include <vector>

#include "integrate/collide.hpp"
#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::engine {

struct SolverConfig {
  std::string method = "auto";                 // auto | exact | verlet | a GSL stepper name
  double rel_tol = integrate::kDefaultRelTol;  // GSL, on scaled variables
  double abs_tol = integrate::kDefaultAbsTol;
  double dt = 0.0;                                              // verlet: fixed step [s] (0: use steps_per_period)
  double steps_per_period = integrate::kDefaultStepsPerPeriod;  // verlet: dt = π √(m*/kp) / N
  bool record_trajectory = false;
};

// Every accepted value of SolverConfig::method.
const std::vector<std::string>& known_methods();

// The method `auto` resolves to for this scene ("exact" or the default GSL stepper).
std::string resolve_method(const model::LawParams& p, const model::Scene& s, const SolverConfig& c);

// Throws std::invalid_argument for an unknown method or a scene the chosen method cannot solve,
// std::runtime_error when a real limit (time, events, steps) is hit.
model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const SolverConfig& c);

}  // namespace luding::engine
