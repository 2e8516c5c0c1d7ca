#include "collide.hpp"

#include <algorithm>
#include <stdexcept>

#include "analytic/collide.hpp"
#include "integrate/collide.hpp"
#include "replay.hpp"

namespace luding::engine {

std::string resolve_method(const model::LawParams& p, const model::Scene& s, const SolverConfig& c) {
  if (c.dem.on) return std::string("dem:") + dem::code_name(c.dem.setup.law.code);
  if (c.method != "auto") return c.method;
  // Where the exact solver cannot go (oblique impacts, local Stokes number): the default stepper.
  return analytic::supports(p, s) ? "exact" : integrate::kDefaultStepper;
}

model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const SolverConfig& c) {
  if (c.dem.on) return collide_dem(p, s, c.dem);
  const std::string m = resolve_method(p, s, c);
  if (m == "exact") {
    analytic::ExactOptions o;
    o.record_trajectory = c.record_trajectory;
    // analytic::collide checks analytic::supports itself (a second check here would cost ~5 % of
    // a collision); only its rejection is translated into the engine's advice.
    try {
      return analytic::collide(p, s, o);
    } catch (const std::invalid_argument&) {
      if (analytic::supports(p, s)) throw;
      throw std::invalid_argument(
          "solver.method exact: this scene has no closed form (oblique impact or viscous with a local Stokes "
          "number); use a GSL method such as rk8pd, or conventions.stokes = impact");
    }
  }
  if (m == "verlet") {
    integrate::VerletOptions o;
    o.dt = c.dt;
    o.steps_per_period = c.steps_per_period;
    o.record_trajectory = c.record_trajectory;
    return integrate::collide_verlet(p, s, o);
  }
  const std::vector<std::string>& names = known_methods();
  if (std::find(names.begin(), names.end(), m) == names.end())
    throw std::invalid_argument("solver.method: unknown method \"" + m + "\"");
  integrate::GslOptions o;
  o.stepper = m;
  o.rel_tol = c.rel_tol;
  o.abs_tol = c.abs_tol;
  o.record_trajectory = c.record_trajectory;
  return integrate::collide_gsl(p, s, o);
}

}  // namespace luding::engine
