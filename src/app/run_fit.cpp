// `fit TARGET.json` (docs/fit.md): one pair, or every pair of a `pairs` TARGET (alone or joint).
#include "app/pairs_fit.hpp"
#include "app/runs.hpp"
#include "io/budget.hpp"
#include "io/dem_fit.hpp"
#include "io/error.hpp"
#include "io/export.hpp"
#include "io/fit_plot.hpp"
#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"
#include "io/pairs.hpp"
#include "io/plot.hpp"
#include "io/target.hpp"
#include "io/target_checks.hpp"

namespace luding::app {

using nlohmann::json;

namespace {
// The request's overrides of the TARGET (solver, optimizer), and what the export can hold,
// checked before fitting.
void prepare(io::Target& t, const Request& r) {
  io::override_solver(t.c, r.values.text("method"), r.values.real("rel_tol"), r.values.real("abs_tol"));
  if (auto a = r.values.text("algorithm")) t.optimizer.algorithm = *a;
  if (auto n = r.values.integer("max_evaluations")) t.optimizer.max_evaluations = long(*n);
  if (auto s = r.values.integer("seed")) t.optimizer.seed = unsigned(*s);
  io::check_export_capabilities(t, r.values.text("export"));
}

void note(const Request& r, const std::string& line) {
  if (r.hooks.note) r.hooks.note(line);
}

// One prepared single-pair fit: its result document; `single` adds the export and the plot (a
// `pairs` TARGET does those over all pairs).
json fit_prepared(io::Target t, const Request& r, bool single, const std::string& pair) {
  fit::FitOptions fo = io::fit_options(t.optimizer);
  fit::Problem problem = io::build_problem(t);
  const bool given = fo.optimizer.max_evaluations > 0;
  const long budget = given ? fo.optimizer.max_evaluations
                            : fit::default_budget(problem.free.size(), t.restitution.size() + t.contact_time.size(),
                                                  t.pull_off.size());
  io::budget::check_fit(t, budget, given);  // docs/cli.md "Work budget"
  if (r.hooks.fit_progress) fo.optimizer.progress = r.hooks.fit_progress(budget);
  const fit::FitResult res = fit::fit(problem, fo);
  if (r.hooks.fit_done) r.hooks.fit_done(res, pair);
  json j = io::fit_json(t, res, res.optimizer.max_evaluations, fo.optimizer.seed);
  io::add_dem_fit(t, res, j);  // case.dem: the dt-aware block and its warnings
  for (const auto& w : j["warnings"]) note(r, "fit: warning: " + w.get<std::string>());  // each once, merged
  if (single && r.values.text("export")) {
    std::vector<double> v;
    for (const auto& d : t.restitution) v.push_back(d.velocity);
    j["export"] = io::fitted_export(t.c, res.law, *r.values.text("export"), v);
  }
  if (single && !r.plot.empty()) {
    if (io::gnuplot_available())
      io::plot_fit(t, res, r.plot);
    else
      note(r, "ludingcal: --plot skipped: gnuplot not found (apt-get install gnuplot-nox)");
  }
  return j;
}

// Several pairs (docs/fit.md "Several materials"): each pair's single-pair fit, one block each.
json fit_all_pairs(const Request& r) {
  if (!r.plot.empty()) throw io::InputError("--plot", "not drawn for a TARGET with pairs (fit one pair to plot it)");
  PairsFitHooks h;
  h.prepare = [&](io::Target& t) { prepare(t, r); };
  h.fit_one = [&](io::Target t) { return fit_prepared(std::move(t), r, false, ""); };
  h.started = [&](const io::PairTarget& p) {
    note(r, "fit: pair \"" + p.name + "\" (types " + std::to_string(p.i) + ", " + std::to_string(p.j) + ")");
  };
  h.progress = r.hooks.fit_progress;
  h.report = [&](const io::PairTarget& p, const fit::FitResult& res) {
    if (r.hooks.fit_done) r.hooks.fit_done(res, p.name);
  };
  json j = fit_pairs(r.doc, h);  // its messages name pairs[k], as the CLI always did
  if (const auto code = r.values.text("export")) {
    try {  // after the fits: a refused export (a continuum pair, another dt) must not lose them
      j["export"] = {{"code", *code}, {"text", io::export_pairs(j, *code, {})}};
    } catch (const std::exception& e) {
      note(r, "fit: warning: --export " + *code + " not written: " + e.what() +
                  " (write it from the result: ludingcal export RESULT --to " + *code + " --dt DT)");
    }
  }
  return j;
}
}  // namespace

Reply run_fit(const Request& r) {
  Reply out;
  if (io::has_pairs(r.doc)) {
    out.doc = fit_all_pairs(r);
    return out;
  }
  io::Target t = in_source(r, [&] { return io::parse_target(r.doc); });
  prepare(t, r);
  out.doc = fit_prepared(std::move(t), r, true, "");
  return out;
}

}  // namespace luding::app
