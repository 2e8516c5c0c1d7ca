#include "collide.hpp"

#include <stdexcept>

#include "analytic/collide.hpp"
#include "integrate/collide.hpp"
#include "replay.hpp"

namespace luding::engine {

namespace {
// What `auto` stands for here. Where the exact solver cannot go (oblique impacts, local Stokes
// number): the default stepper.
Method concrete(const model::LawParams& p, const model::Scene& s, const Method& m) {
  if (m.family != MethodFamily::automatic) return m;
  return analytic::supports(p, s) ? Method{MethodFamily::exact} : Method{MethodFamily::gsl, integrate::kDefaultStepper};
}
}  // namespace

std::string resolve_method(const model::LawParams& p, const model::Scene& s, const SolverConfig& c) {
  if (c.dem.on) return std::string("dem:") + dem::code_name(c.dem.setup.law.code);
  return method_name(concrete(p, s, c.method));
}

model::CollisionResult collide(const model::LawParams& p, const model::Scene& s, const SolverConfig& c) {
  if (c.dem.on) return collide_dem(p, s, c.dem);
  const Method m = concrete(p, s, c.method);
  if (m.family == MethodFamily::exact) {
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
  if (m.family == MethodFamily::verlet) {
    integrate::VerletOptions o;
    o.dt = c.dt;
    o.steps_per_period = c.steps_per_period;
    o.record_trajectory = c.record_trajectory;
    return integrate::collide_verlet(p, s, o);
  }
  integrate::GslOptions o;
  o.stepper = m.stepper;
  o.rel_tol = c.rel_tol;
  o.abs_tol = c.abs_tol;
  o.record_trajectory = c.record_trajectory;
  return integrate::collide_gsl(p, s, o);
}

}  // namespace luding::engine
