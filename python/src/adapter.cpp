#include "adapter.hpp"

#include <cmath>
#include <stdexcept>

#include "cli/cmd_collide.hpp"
#include "cli/cmd_curve.hpp"
#include "cli/cmd_export.hpp"
#include "cli/cmd_fit.hpp"
#include "cli/cmd_sweep.hpp"
#include "cli/cmd_synth.hpp"
#include "cli/common.hpp"
#include "cli/dem_hooks.hpp"
#include "io/dem_fit.hpp"
#include "engine/sweep.hpp"
#include "engine/collide.hpp"
#include "io/case.hpp"
#include "io/export.hpp"
#include "io/parameters.hpp"
#include "io/target.hpp"

namespace luding::python {

using nlohmann::json;

namespace {
cli::SolverOverrides overrides(const SolverKeywords& k) { return {k.method, k.rel_tol, k.abs_tol}; }

// As the CLI reads a case: the command's needs, then the solver overrides (also echoed).
io::Case read_case(const json& c, const io::Needs& needs, const SolverKeywords& k) {
  io::Case out = io::parse_case(c, needs);
  cli::apply(overrides(k), out);
  return out;
}
}  // namespace

json curve(const json& c, int points, engine::Curve* out) {
  if (points < 0 || points > 100000)  // the CLI's --points range
    throw std::invalid_argument("points: must be in [0, 100000], got " + std::to_string(points));
  return cli::curve_result(io::parse_case(c, io::Needs{.path = true}), points, out);
}

json collide(const json& c, const SolverKeywords& k, bool trajectory, model::CollisionResult* out) {
  io::Case cs = read_case(c, io::Needs{.mass = true, .impact = true}, k);
  cs.solver.record_trajectory = trajectory;
  if (cs.dem.on) return cli::dem_collide_result(cs);  // the replay, as `ludingcal collide` (docs/dialects.md)
  return cli::collide_result(cs, out);
}

json sweep(const json& c, const SolverKeywords& k, unsigned threads, bool events, const Poll& poll) {
  const io::Case cs = read_case(c, io::Needs{.mass = true, .sweep = true}, k);
  engine::SweepOptions so;
  so.threads = threads;
  so.keep_events = events;
  if (poll) so.progress = [&](std::size_t, std::size_t) { poll(); };  // after each block of points
  if (cs.dem.on) return json::parse(cli::dem_sweep_text(cs, cli::OutputOptions{}));  // as `ludingcal sweep`
  return cli::sweep_result(cs, so);
}

json fit(const json& target, const FitKeywords& k, const Poll& poll) {
  io::Target t = io::parse_target(target);
  cli::apply(overrides(k.solver), t.c);
  if (k.algorithm) t.optimizer.algorithm = *k.algorithm;
  if (k.max_evaluations) {  // the CLI's --max-evaluations range
    if (*k.max_evaluations < 10 || *k.max_evaluations > 100000000)
      throw std::invalid_argument("max_evaluations: must be in [10, 100000000], got " +
                                  std::to_string(*k.max_evaluations));
    t.optimizer.max_evaluations = *k.max_evaluations;
  }
  if (k.seed) t.optimizer.seed = *k.seed;
  fit::FitOptions fo = cli::fit_options(t.optimizer);
  if (poll) fo.optimizer.progress = [&](const fit::Progress&) { poll(); };
  const fit::FitResult r = fit::fit(cli::build_problem(t), fo);
  json j = cli::fit_json(t, r, r.optimizer.max_evaluations, fo.optimizer.seed);  // the budget used, as the CLI
  io::add_dem_fit(t, r, j);  // case.dem: the dt-aware block and its warnings, as `ludingcal fit`
  return j;
}

json synth(const json& spec, const std::optional<bool>& noise, const std::optional<unsigned long long>& seed) {
  return cli::synthesize(spec, noise, seed);
}

// The rows of the parameter table `ludingcal params` prints, as records.
json params() {
  json rows = json::array();
  for (const auto& p : io::contact_parameters()) {
    const char* free = p.free == model::Free::yes ? "yes" : p.free == model::Free::later ? "later" : "no";
    rows.push_back({{"name", p.name}, {"symbol", p.symbol}, {"symbol_in_contact", p.symbol_in_contact},
                    {"unit", p.unit}, {"restriction", io::bound_of(p.domain).describe()},
                    {"default", std::isnan(p.fallback) ? json(nullptr) : json(p.fallback)},
                    {"fit_free", free}, {"doc", p.doc}});
  }
  return rows;
}

std::vector<double> restitution(const json& c, const std::vector<double>& velocities, const SolverKeywords& k,
                                unsigned threads) {
  const io::Case cs = read_case(c, io::Needs{.mass = true}, k);
  const std::vector<double> v = io::parse_velocity_list(json(velocities), "velocities");  // the sweep's checks
  std::vector<double> e(v.size());
  engine::parallel_for(v.size(), threads, [&](std::size_t i) {
    model::Scene s = cs.scene;
    s.approach_speed = v[i];
    e[i] = engine::collide(cs.law, s, cs.solver).restitution;
  });
  return e;
}

bool export_available() { return true; }

// `ludingcal export` on a document: a CASE or a fit result (docs/dialects.md "Exports").
std::string export_text(const json& document, const std::string& code) {
  return cli::export_case(io::export_source(document, "the document"), code);
}

std::string version() { return LUDINGCAL_VERSION; }

}  // namespace luding::python
