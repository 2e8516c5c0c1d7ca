#include "measure.hpp"

#include <exception>

namespace luding::bench {

engine::SolverConfig gsl_config(const std::string& stepper, double rel_tol, double abs_tol) {
  engine::SolverConfig c;
  c.method = *engine::method_by_name(stepper);
  c.rel_tol = rel_tol;
  c.abs_tol = abs_tol;
  return c;
}

engine::SolverConfig verlet_config(double n) {
  engine::SolverConfig c;
  c.method = {engine::MethodFamily::verlet};
  c.steps_per_period = n;
  return c;
}

engine::SolverConfig exact_config() {
  engine::SolverConfig c;
  c.method = {engine::MethodFamily::exact};
  return c;
}

std::vector<Run> plan_runs(const RunPlan& plan, bool head_on) {
  std::vector<Run> runs;
  if (head_on) runs.push_back({"exact", 0.0, exact_config(), false});
  for (const std::string& s : plan.steppers)
    for (double tol : plan.tolerances) runs.push_back({s, tol, gsl_config(s, tol, plan.abs_ratio * tol), false});
  if (!head_on) return runs;
  for (double n : plan.verlet_n) runs.push_back({"verlet", n, verlet_config(n), false});
  for (double n : plan.verlet_extended) runs.push_back({"verlet", n, verlet_config(n), true});
  return runs;
}

Point measure(const Case& c, const Run& r, const model::CollisionResult& ref, const TimingOptions& t) {
  Point p;
  p.run = r;
  const double t0 = now_seconds();
  try {
    const model::CollisionResult res = engine::collide(c.law, c.scene, r.config);
    p.first_call_seconds = now_seconds() - t0;
    p.err = compare(res, ref);
    p.steps = res.solver.steps;
    p.rhs_evaluations = res.solver.rhs_evaluations;
    p.events = static_cast<long>(res.events.size());
    p.time = time_calls([&] { return engine::collide(c.law, c.scene, r.config).max_overlap; }, t);
  } catch (const std::exception& e) {
    p.failure = e.what();
    p.first_call_seconds = now_seconds() - t0;
  }
  return p;
}

}  // namespace luding::bench
