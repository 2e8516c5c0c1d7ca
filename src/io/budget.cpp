#include "budget.hpp"

#include <algorithm>
#include <cmath>

#include "dem.hpp"
#include "echo.hpp"
#include "engine/collide.hpp"
#include "error.hpp"
#include "model/time_step.hpp"
#include "number_format.hpp"
#include "target.hpp"

namespace luding::io::budget {

namespace {
constexpr double kStuckPeriods = 100;      // dem::ReplaySetup::stuck_periods
constexpr double kMaxReplaySteps = 1e9;    // dem/replay.cpp kMaxSteps: one replay's own bound  // dem::ReplaySetup::stuck_periods: a replay that sticks runs this long

struct Stepper {
  double dt = 0.0;        // [s]
  double approach = 0.0;  // gap before contact [m] (DEM start_gap)
  double phases = 1.0;
};

// The fixed-step engine of the case, or dt = 0 when it has none (exact, GSL).
Stepper stepper(const Case& c) {
  if (c.dem.on) return {dem_dt(c), c.dem.start_gap, c.dem.average ? double(c.dem.phases) : 1.0};
  if (c.solver.method.family == engine::MethodFamily::verlet) return {verlet_dt(c), 0.0, 1.0};
  return {};
}

// Contact duration at v. A dem replay: its own steps at v (one phase, less the approach), since it
// stops where it is captured (engine/replay.hpp), which the continuum cannot tell; a fixed-step
// Verlet: the exact (or GSL) continuum answer, where a pair that sticks runs to the stuck limit.
// The bound kStuckPeriods t_c(k1) when neither can say.
double contact_duration(const Case& c, double v, bool replay) {
  const double bound = kStuckPeriods * model::contact_period(c.pair.m_eff, c.law.k1);
  try {
    model::Scene s = c.scene;
    s.approach_speed = v;
    if (replay) {
      engine::SolverConfig one = c.solver;
      one.dem.phases = 1;
      const model::CollisionResult r = engine::collide(c.law, s, one);
      const double dt = dem_dt(c), steps = double(r.solver.steps) - c.dem.start_gap / v / dt;
      return std::clamp(steps * dt, 0.0, bound);
    }
    engine::SolverConfig sc;  // auto: exact where the scene allows it
    const model::CollisionResult r = engine::collide(c.law, s, sc);
    return r.stuck || !std::isfinite(r.contact_time) ? bound : r.contact_time;
  } catch (const std::exception&) {
    return bound;
  }
}

// Σ over the velocities of (approach + contact)/dt, × phases. Refined: the contact times of at
// most kSamples velocities spread over the sorted list (≤ ~10 ms of exact or GSL collisions),
// each standing for its share of the list; the approach term is summed exactly.
constexpr std::size_t kSamples = 1024;
constexpr double kSampleSteps = 2e7;
double sum_steps(const Case& c, const Stepper& st, const std::vector<double>& velocities, bool refined) {
  const double bound = kStuckPeriods * model::contact_period(c.pair.m_eff, c.law.k1);
  double steps = 0.0;
  for (double v : velocities) steps += st.approach / v / st.dt;
  if (!refined) return (steps + double(velocities.size()) * bound / st.dt) * st.phases;
  std::vector<double> sorted = velocities;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = std::min(kSamples, sorted.size());
  double contact = 0.0;
  // The samples replayed only while their worst case (every one stuck to the limit) stays below
  // kSampleSteps (~0.4 s): else the continuum's contact times, as for Verlet.
  const bool replay = c.dem.on && double(n) * bound / st.dt <= kSampleSteps;
  for (std::size_t k = 0; k < n; ++k)
    contact += contact_duration(c, sorted[(2 * k + 1) * sorted.size() / (2 * n)], replay);
  return (steps + contact * double(sorted.size()) / double(n) / st.dt) * st.phases;
}

// The keys the user wrote that set the fixed-step work, for the message.
std::string keys_of(const Case& c, std::size_t velocities) {
  std::string k;
  if (c.dem.on) {
    k = c.dem.dt > 0.0 ? "dem.dt" : "dem.steps_per_period";
    if (c.dem.average) k += ", dem.phases";
    if (c.dem.start_gap > 0.0) k += ", dem.start_gap";
  } else {
    k = c.solver.dt > 0.0 ? "solver.dt" : "solver.steps_per_period";
  }
  return velocities > 1 ? k + ", sweep.velocities" : k;
}

// k1 where the fit starts: the case's, else the free k1's start or the centre of its bounds
// (as io/target.cpp places it); NaN when the bounds are derived later.
double start_k1(const Target& t) {
  if (std::isfinite(t.c.law.k1)) return t.c.law.k1;
  for (const auto& f : t.free)
    if (f.param == fit::Param::k1) {
      if (std::isfinite(f.start)) return f.start;
      if (f.lo > 0.0 && std::isfinite(f.hi)) return std::sqrt(f.lo) * std::sqrt(f.hi);
    }
  return NAN;
}

[[noreturn]] void refuse(const std::string& path, const std::string& what, double estimate, double limit,
                         const char* unit, const std::string& advice) {
  throw InputError(path, "estimated work " + short_number(estimate) + " " + unit + " (" + what +
                             ") exceeds the limit of " + short_number(limit) + " " + unit +
                             " (docs/cli.md \"Work budget\"); " + advice);
}
}  // namespace

double fixed_steps(const Case& c, const std::vector<double>& velocities) {
  const Stepper st = stepper(c);
  if (!(st.dt > 0.0) || velocities.empty()) return 0.0;
  const double bound = sum_steps(c, st, velocities, false);
  return bound <= kMaxSteps ? bound : sum_steps(c, st, velocities, true);
}

void check_case(const Case& c, const std::vector<double>& velocities) {
  if (!std::isfinite(c.law.k1)) return;  // a fit's case with k1 free: check_fit bounds its work
  const Stepper one = stepper(c);
  if (c.dem.on && one.dt > 0.0 && !velocities.empty()) {
    // dem::replay refuses a replay that could run 1e9 steps before it is declared stuck; the
    // same bound here names the keys (the slowest velocity has the longest approach).
    const double v = *std::min_element(velocities.begin(), velocities.end());
    const double most = (one.approach / v + kStuckPeriods * model::contact_period(c.pair.m_eff, c.law.k1)) / one.dt;
    if (!(most < kMaxReplaySteps))
      throw InputError("dem", "a replay at v = " + number_text(v) + " m/s may run " + short_number(most) +
                                  " steps (start_gap/(v dt) + 100 t_c/dt on k1, until it counts as stuck), more than the " +
                                  short_number(kMaxReplaySteps) + " of one replay; set by " + keys_of(c, 1) +
                                  "; give a larger dem.dt (fewer dem.steps_per_period)");
  }
  const double steps = fixed_steps(c, velocities);
  if (!(steps > kMaxSteps) && std::isfinite(steps) && !std::isnan(steps)) return;
  const Stepper st = stepper(c);
  const std::string keys = keys_of(c, velocities.size());
  const std::string what = short_number(st.phases) + (st.phases == 1 ? " phase" : " phases") + " × " +
                           short_number(double(velocities.size())) +
                           (velocities.size() == 1 ? " velocity" : " velocities") + " × " +
                           short_number(steps / st.phases / double(velocities.size())) + " steps of dt = " +
                           short_number(st.dt) + " s" + (velocities.size() > 1 ? " on average" : "") +
                           "; set by " + keys;
  refuse(c.dem.on ? "dem" : "solver", what, steps, kMaxSteps, "steps",
         c.dem.on ? "a larger dem.dt (fewer dem.steps_per_period), fewer dem.phases or fewer velocities"
                  : "a larger solver.dt (fewer solver.steps_per_period), or the exact solver");
}

void check_fit(const Target& t, long evaluations, bool given) {
  const double data = double(t.restitution.size() + t.contact_time.size());
  const std::string evals = given ? "optimizer.max_evaluations (or --max-evaluations)" : "the default budget";
  const double collisions = double(evaluations) * data;
  if (collisions > kMaxCollisions)
    refuse("optimizer.max_evaluations",
           short_number(double(evaluations)) + " evaluations of " + evals + " × " + short_number(data) +
               " restitution and contact-time data",
           collisions, kMaxCollisions, "collisions", "fewer optimizer.max_evaluations or fewer data");
  if (!t.c.dem.on) return;
  // Steps per replay: one contact period on kp at steps_per_period (the shortest a contact
  // lasts); with a fixed dem.dt, t_c on k1 at the fit's start (the case's k1, or the start of a
  // free k1: its start value or the centre of its bounds), at least one step.
  const double per_replay = t.c.dem.dt > 0.0 ? std::max(1.0, model::contact_period(t.c.pair.m_eff, start_k1(t)) /
                                                                  t.c.dem.dt)
                                             : t.c.dem.steps_per_period;
  const double phases = t.c.dem.average ? double(t.c.dem.phases) : 1.0;
  const double steps = collisions * phases * per_replay;
  if (steps > kMaxSteps)
    refuse("dem", short_number(double(evaluations)) + " evaluations of " + evals + " × " + short_number(data) +
                      " data × " + short_number(phases) + " dem.phases × " + short_number(per_replay) + " steps per replay (" +
                      (t.c.dem.dt > 0.0 ? "t_c on k1 at the start / dem.dt" : "one period, dem.steps_per_period") + ")",
           steps, kMaxSteps, "steps", "a larger dem.dt (fewer dem.steps_per_period), fewer dem.phases or evaluations");
}

}  // namespace luding::io::budget
