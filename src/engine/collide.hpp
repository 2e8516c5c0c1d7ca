#pragma once
// One two-body collision by the engine the case asks for (docs/architecture.md):
// `exact` (analytic/), `verlet` (integrate/, DEM baseline) or a GSL stepper (integrate/);
// `auto` takes the exact solver where the scene allows it and the default GSL stepper otherwise.
// With SolverConfig::dem on, the method is `dem:<code>`: the code's fixed-step replay (dem/,
// engine/replay.hpp), whatever `method` says (that stays the continuum's method).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/oblique.hpp"
#include "dem/replay.hpp"
#include "integrate/collide.hpp"
#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::engine {

// The method `dem:<code>` (a case's `dem` section, docs/dialects.md): the code's side of the
// replay. The law (dem::with_law) and v0 come from each collision's LawParams and Scene.
struct DemConfig {
  bool on = false;
  // code, a12 as the code forms it, limitForce, reset; bodies (m2 = 0: a wall); start gap.
  dem::ReplaySetup setup;
  double dt = 0.0;                // [s]; 0: from steps_per_period
  double steps_per_period = 0.0;  // dt = π √(m*/kp)/N on each collision's kp (model::fixed_step)
  int phases = 1;                 // start phases averaged (`phase: average`); 1: as given
  dem::ObliqueLaw oblique;        // the tangential contact of oblique replays (dem.tangential, ratios)
};

// What `solver.method` asks for: the exact solver, the DEM baseline, a GSL stepper, or auto.
// The string is read once at the JSON edge (io/case.cpp: method_by_name) and written back by
// method_name, the same string.
enum class MethodFamily { automatic, exact, verlet, gsl };
struct Method {
  MethodFamily family = MethodFamily::automatic;
  integrate::Stepper stepper = integrate::kDefaultStepper;  // family gsl only
  friend bool operator==(const Method&, const Method&) = default;
};
std::string method_name(const Method& m);                     // "auto", "exact", "verlet", "rk8pd", ...
std::optional<Method> method_by_name(std::string_view name);  // nullopt: not in known_methods()

struct SolverConfig {
  Method method;                               // auto | exact | verlet | a GSL stepper
  double rel_tol = integrate::kDefaultRelTol;  // GSL, on scaled variables
  double abs_tol = integrate::kDefaultAbsTol;
  double dt = 0.0;                                              // verlet: fixed step [s] (0: use steps_per_period)
  double steps_per_period = integrate::kDefaultStepsPerPeriod;  // verlet: dt = π √(m*/kp) / N
  bool record_trajectory = false;
  DemConfig dem;  // on: the method is dem:<code>
};

// Every accepted value of SolverConfig::method.
const std::vector<std::string>& known_methods();

// The name of the method `auto` resolves to for this scene ("exact" or the default GSL
// stepper), else of c.method; with dem on, "dem:<code>".
std::string resolve_method(const model::LawParams& p, const model::Scene& s, const SolverConfig& c);

// Throws std::invalid_argument for a scene the chosen method cannot solve,
// std::runtime_error when a real limit (time, events, steps) is hit.
model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const SolverConfig& c);

}  // namespace luding::engine
