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
#include "io/pairs.hpp"
#include "io/pairs_fit.hpp"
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

namespace {
void apply_keywords(io::Target& t, const FitKeywords& k) {
  io::override_solver(t.c, k.solver.method, k.solver.rel_tol, k.solver.abs_tol);
  if (k.algorithm) t.optimizer.algorithm = *k.algorithm;
  if (k.max_evaluations) {  // the CLI's --max-evaluations range
    if (*k.max_evaluations < io::kMinEvaluations || *k.max_evaluations > io::kMaxEvaluations)
      throw std::invalid_argument("max_evaluations: must be in [" + std::to_string(io::kMinEvaluations) + ", " +
                                  std::to_string(io::kMaxEvaluations) + "], got " + std::to_string(*k.max_evaluations));
    t.optimizer.max_evaluations = *k.max_evaluations;
  }
  if (k.seed) t.optimizer.seed = *k.seed;
}

json fit_one(const io::Target& t, const Poll& poll) {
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
}  // namespace

// A TARGET with `pairs` goes through io::fit_pairs, as `ludingcal fit` (docs/fit.md "Several materials").
json fit(const json& target, const FitKeywords& k, const Poll& poll) {
  if (io::has_pairs(target)) {
    io::PairsFitHooks h;
    h.prepare = [&](io::Target& t) { apply_keywords(t, k); };
    h.fit_one = [&](io::Target t) { return fit_one(t, poll); };
    if (poll) h.progress = [&](long) { return std::function<void(const fit::Progress&)>([&](const fit::Progress&) { poll(); }); };
    return io::fit_pairs(target, h);
  }
  io::Target t = io::parse_target(target);
  apply_keywords(t, k);
  return fit_one(t, poll);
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

// `ludingcal export` on a document: a CASE, a fit result or a `pairs` fit result, at the CLI's
// step (io::export_step: the fit's dt, t_c/50 for a continuum fit, `dt` when given; docs/dialects.md
// "Time step"), exactly the text `export FILE --to CODE [--dt DT]` prints.
std::string export_text(const json& document, const std::string& code, std::optional<double> dt) {
  if (io::is_pairs_result(document)) return io::export_pairs(document, code, dt);
  return io::export_at(io::export_source_of(document, "the document"), code, dt);
}

std::string version() { return LUDINGCAL_VERSION; }

}  // namespace luding::python
