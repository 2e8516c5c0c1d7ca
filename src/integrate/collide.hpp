#pragma once
// Numerical collision engines (docs/integrator.md): a GSL odeiv2 event loop whose right-hand side
// is fixed to the current branch of the law (switches located as events with the switching table
// of model/switching.hpp), and the fixed-step velocity-Verlet baseline that DEM codes run.
// Both return the same model::CollisionResult as the exact solver (analytic/).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/collision.hpp"
#include "model/params.hpp"
#include "model/time_step.hpp"

namespace luding::integrate {

// The defaults of the numerical engines, here only (engine::SolverConfig takes them too). The
// stepper and tolerances are those of the work-precision benchmark (docs/benchmarks.md); N = 50
// steps per contact time is MercuryDPM's dt = (π/50) √(m*/kp) (model.md §6).
// GSL odeiv2's steppers (gsl_odeiv2_step_<name>; integrate/gsl_handles.cpp maps each to its
// type). The names are the `solver.method` strings: stepper_name / stepper_by_name.
enum class Stepper { rk2, rk4, rkf45, rkck, rk8pd, msadams, msbdf, rk4imp, rk2imp, rk1imp, bsimp };
inline constexpr Stepper kDefaultStepper = Stepper::rk8pd;
inline constexpr double kDefaultRelTol = 1e-10;
inline constexpr double kDefaultAbsTol = 1e-14;
inline constexpr double kDefaultStepsPerPeriod = model::kMercuryStepsPerPeriod;

struct GslOptions {
  Stepper stepper = kDefaultStepper;
  double rel_tol = kDefaultRelTol;  // on the scaled variables (δ/D, δ'/v0, energies/(m* v0²))
  double abs_tol = kDefaultAbsTol;
  bool record_trajectory = false;
  double max_time_periods = 1e7;  // real time limit in units of 2π√(m*/k1): hitting it throws
};

// What the engines know beyond model::CollisionResult (as analytic::ExactReport).
struct IntegrateReport {
  // Stuck runs: the energy the captured pair keeps [J] — kinetic + the elastic energy stored on
  // its line (f_hys²/(2 k2), taken out of `plastic`) + the potential of f0 and of the non-contact
  // force relative to the start level (+ the tangential ½ m_t u² + ½ k_t ξ²). Then
  // impact = rebound + plastic + viscous + friction + energy_left. Zero for runs that exit.
  // The same number as CollisionResult::energy.left.
  double energy_left = 0.0;
};

// Throws std::invalid_argument for bad options or scene, std::runtime_error when GSL fails or
// the time / event limit is hit (never a silent result).
model::CollisionResult collide_gsl(const model::LawParams& p, const model::Scene& s, const GslOptions& o = {});
model::CollisionResult collide_gsl(const model::LawParams& p, const model::Scene& s, const GslOptions& o,
                                   IntegrateReport& report);

struct VerletOptions {
  double dt = 0.0;                                   // fixed step [s]; if 0, use steps_per_period
  double steps_per_period = kDefaultStepsPerPeriod;  // dt = t_c/N, t_c = π √(m*/kp)
  bool record_trajectory = false;
  long max_steps = 100000000;  // real limit: throws
};

// Head-on only (oblique scenes: std::invalid_argument).
model::CollisionResult collide_verlet(const model::LawParams& p, const model::Scene& s, const VerletOptions& o = {});
model::CollisionResult collide_verlet(const model::LawParams& p, const model::Scene& s, const VerletOptions& o,
                                      IntegrateReport& report);

// The names of every Stepper, in the order of the enum.
std::vector<std::string> gsl_steppers();
const char* stepper_name(Stepper s);
std::optional<Stepper> stepper_by_name(std::string_view name);  // nullopt: no such stepper

}  // namespace luding::integrate
