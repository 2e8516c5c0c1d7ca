#include "adapter.hpp"

#include <cmath>
#include <stdexcept>

#include "engine/collide.hpp"
#include "engine/sweep.hpp"
#include "io/budget.hpp"
#include "io/case.hpp"
#include "io/command_results.hpp"
#include "io/dem.hpp"
#include "io/dem_fit.hpp"
#include "io/export.hpp"
#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"
#include "io/json_read.hpp"
#include "io/parameters.hpp"
#include "io/synth.hpp"
#include "io/target.hpp"

namespace luding::python {

using nlohmann::json;

namespace {
// As the CLI reads a case: the command's needs, then the solver overrides (also echoed).
io::Case read_case(const json& c, const io::Needs& needs, const SolverKeywords& k) {
  io::Case out = io::parse_case(c, needs);
  io::override_solver(out, k.method, k.rel_tol, k.abs_tol);
  return out;
}
}  // namespace

json curve(const json& c, int points, engine::Curve* out) {
  if (points < 0 || points > io::kMaxCurveDensity)  // the CLI's --points range
    throw std::invalid_argument("points: must be in [0, " + std::to_string(io::kMaxCurveDensity) + "], got " +
                                std::to_string(points));
  return io::curve_result(io::parse_case(c, io::Needs{.path = true}), points, out);
}

json collide(const json& c, const SolverKeywords& k, bool trajectory, model::CollisionResult* out) {
  io::Case cs = read_case(c, io::Needs{.mass = true, .impact = true}, k);
  cs.solver.record_trajectory = trajectory;
  if (cs.dem.on) return io::dem_collide_result(cs);  // the replay, as `ludingcal collide` (docs/dialects.md)
  return io::collide_result(cs, out);
}

json sweep(const json& c, const SolverKeywords& k, unsigned threads, bool events, const Poll& poll) {
  const io::Case cs = read_case(c, io::Needs{.mass = true, .sweep = true, .threads = threads}, k);
  engine::SweepOptions so;
  so.threads = threads;
  so.keep_events = events;
  if (poll) so.progress = [&](std::size_t, std::size_t) { poll(); };        // as chunks of points finish
  return io::sweep_result(cs, so);
}

json fit(const json& target, const FitKeywords& k, const Poll& poll) {
  io::Target t = io::parse_target(target);
  io::override_solver(t.c, k.solver.method, k.solver.rel_tol, k.solver.abs_tol);
  if (k.algorithm) t.optimizer.algorithm = *k.algorithm;
  if (k.max_evaluations) {  // the CLI's --max-evaluations range
    if (*k.max_evaluations < io::kMinEvaluations || *k.max_evaluations > io::kMaxEvaluations)
      throw std::invalid_argument("max_evaluations: must be in [" + std::to_string(io::kMinEvaluations) + ", " +
                                  std::to_string(io::kMaxEvaluations) + "], got " + std::to_string(*k.max_evaluations));
    t.optimizer.max_evaluations = *k.max_evaluations;
  }
  if (k.seed) t.optimizer.seed = *k.seed;
  fit::FitOptions fo = io::fit_options(t.optimizer);
  fit::Problem problem = io::build_problem(t);
  const bool given = fo.optimizer.max_evaluations > 0;  // the CLI's check (docs/cli.md "Work budget")
  io::budget::check_fit(t, given ? fo.optimizer.max_evaluations
                                 : fit::default_budget(problem.free.size(), t.restitution.size() + t.contact_time.size(),
                                                       t.pull_off.size()),
                        given);
  if (poll) fo.optimizer.progress = [&](const fit::Progress&) { poll(); };
  const fit::FitResult r = fit::fit(problem, fo);
  json j = io::fit_json(t, r, r.optimizer.max_evaluations, fo.optimizer.seed);  // the budget used, as the CLI
  io::add_dem_fit(t, r, j);  // case.dem: the dt-aware block and its warnings, as `ludingcal fit`
  return j;
}

json synth(const json& spec, const std::optional<bool>& noise, const std::optional<unsigned long long>& seed) {
  return io::synthesize(spec, noise, seed);
}

// The rows of the parameter table `ludingcal params` prints, as records.
json params() {
  json rows = json::array();
  for (const auto& p : io::contact_parameters()) {
    const char* free = p.free == model::Free::yes ? "yes" : p.free == model::Free::later ? "later" : "no";
    rows.push_back({{"name", p.name},
                    {"symbol", p.symbol},
                    {"symbol_in_contact", p.symbol_in_contact},
                    {"unit", p.unit},
                    {"restriction", io::bound_of(p.domain).describe()},
                    {"default", std::isnan(p.fallback) ? json(nullptr) : json(p.fallback)},
                    {"fit_free", free},
                    {"doc", p.doc}});
  }
  return rows;
}

std::vector<double> restitution(const json& c, const std::vector<double>& velocities, const SolverKeywords& k,
                                unsigned threads) {
  const io::Case cs = read_case(c, io::Needs{.mass = true}, k);  // the case is checked, even for no velocities
  io::check_dem(cs);  // with dem: the replay, through engine::collide (method dem:<code>)
  if (velocities.empty()) return {};
  const std::vector<double> v = io::parse_velocity_list(json(velocities), "velocities");  // the sweep's checks
  io::budget::check_case(cs, v);  // dem / verlet work over these velocities (docs/cli.md "Work budget")
  std::vector<double> e(v.size());
  engine::parallel_for(v.size(), threads, [&](std::size_t i) {
    model::Scene s = cs.scene;
    s.approach_speed = v[i];
    e[i] = engine::collide(cs.law, s, cs.solver).restitution;
  });
  return e;
}

// `ludingcal export` on a document: a CASE or a fit result (docs/dialects.md "Exports").
std::string export_text(const json& document, const std::string& code) {
  return io::export_case(io::export_source(document, "the document"), code);
}

std::string version() { return LUDINGCAL_VERSION; }

}  // namespace luding::python
