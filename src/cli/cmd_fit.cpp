#include "cmd_fit.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "dem/exports.hpp"
#include "io/budget.hpp"
#include "io/dem.hpp"
#include "io/dem_fit.hpp"
#include "io/export.hpp"
#include "io/fit_plot.hpp"
#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"
#include "io/plot.hpp"
#include "io/error.hpp"
#include "io/pairs.hpp"
#include "io/pairs_fit.hpp"
#include "io/target.hpp"
#include "io/target_checks.hpp"

namespace luding::cli {

namespace {
// --export CODE (docs/dialects.md "Exports").
void add_export_option(CLI::App& cmd, std::optional<std::string>& code) {
  cmd.add_option("--export", code, "Add \"export\": {code, text}: the fitted parameters as input for that DEM code")
      ->check(CLI::IsMember(dem::export_targets()));
}
}  // namespace

CLI::App* setup_fit(CLI::App& app, FitCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("fit",
                                     "Calibrate k1, kp, kc, phi_f (and f0) to restitution, pull-off and "
                                     "contact-time data (TARGET.json)");
  cmd->add_option("target", o.target_file, "TARGET.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--algorithm", o.algorithm,
                  "Optimizer pipeline: auto (= " + fit::auto_algorithm() +
                      "), or stages joined by '+' "
                      "(direct_l, crs2, mlsl_lds, isres, ... then sbplx, bobyqa, neldermead, ...)");
  cmd->add_option("--max-evaluations", o.max_evaluations, "Objective evaluations over all stages")
      ->check(CLI::Range(io::kMinEvaluations, io::kMaxEvaluations));
  cmd->add_option("--seed", o.seed, "Seed of the stochastic stages (nlopt::srand)");
  add_export_option(*cmd, o.export_code);
  add_solver_options(*cmd, o.solver);
  add_output_options(*cmd, o.out, false);
  return cmd;
}

namespace {
// Progress on stderr, at most every 0.2 s: stage, evaluations, best objective. Overwritten in
// place with \r on a terminal; a log gets no progress lines (only the summary).
std::function<void(const fit::Progress&)> progress_printer(const OutputOptions& out, long budget) {
  if (out.quiet || !stderr_is_terminal()) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [last, budget](const fit::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(200) && p.evaluations < budget) return;
    *last = now;
    std::fprintf(stderr, "\rfit: %-40.40s evaluations %6ld/%ld  best objective %.6g   ", p.stage.c_str(), p.evaluations,
                 budget, p.best);
  };
}

void report(const fit::FitResult& r) {
  std::fprintf(stderr, "%sfit: %s after %ld evaluations, objective %.6g, %.3f s\n",
               stderr_is_terminal() ? "\r\033[K" : "", r.converged ? "converged" : "NOT converged", r.evaluations,
               r.objective, r.optimizer.seconds);
  std::cerr << io::fit_table(r);
}
}  // namespace

// One single-pair fit of `t` with the command's overrides: its result document (plots and the
// export when asked; a `pairs` TARGET passes `single = false` and does those over all pairs).
static void prepare(io::Target& t, const FitCommandOptions& o) {
    apply(o.solver, t.c);
    if (o.algorithm) t.optimizer.algorithm = *o.algorithm;
    if (o.max_evaluations) t.optimizer.max_evaluations = *o.max_evaluations;
    if (o.seed) t.optimizer.seed = *o.seed;
    io::check_export_capabilities(t, o.export_code);  // before fitting: what the export can hold
}

static nlohmann::json fit_prepared(io::Target t, const FitCommandOptions& o, bool single) {
    fit::FitOptions fo = io::fit_options(t.optimizer);
    fit::Problem problem = io::build_problem(t);
    const long budget =
        fo.optimizer.max_evaluations > 0
            ? fo.optimizer.max_evaluations
            : fit::default_budget(problem.free.size(), t.restitution.size() + t.contact_time.size(), t.pull_off.size());
    io::budget::check_fit(t, budget, fo.optimizer.max_evaluations > 0);  // docs/cli.md "Work budget"
    fo.optimizer.progress = progress_printer(o.out, budget);
    const fit::FitResult r = fit::fit(problem, fo);
    if (!o.out.quiet) report(r);
    nlohmann::json j = io::fit_json(t, r, r.optimizer.max_evaluations, fo.optimizer.seed);
    io::add_dem_fit(t, r, j);
    if (!o.out.quiet)  // every warning once, merged per kind (the input checks, the fit, case.dem)
      for (const auto& w : j["warnings"]) std::cerr << "fit: warning: " << w.get<std::string>() << "\n";
    if (o.export_code && single) {
      std::vector<double> v;
      for (const auto& d : t.restitution) v.push_back(d.velocity);
      j["export"] = io::fitted_export(t.c, r.law, *o.export_code, v);
    }
    if (!o.out.plot.empty() && single) {
      if (io::gnuplot_available())
        io::plot_fit(t, r, o.out.plot);
      else
        std::cerr << "ludingcal: --plot skipped: gnuplot not found (apt-get install gnuplot-nox)\n";
    }
    return j;
}

static nlohmann::json fit_target(io::Target t, const FitCommandOptions& o, bool single) {
    prepare(t, o);
    return fit_prepared(std::move(t), o, single);
}

int run_fit(const FitCommandOptions& o) {
  return guarded([&] {
    check_output_options(o.out);
    nlohmann::json doc;
    try {  // the messages of load_target: " (in FILE)" after the reason
      doc = io::read_json_file(o.target_file);
    } catch (const io::InputError& e) {
      throw io::InputError(e.path(), e.message() + " (in " + o.target_file + ")");
    }
    if (!io::has_pairs(doc)) {
      emit(o.out, dump(fit_target(io::load_target(o.target_file), o, true)));
      return;
    }
    // Several pairs (docs/fit.md "Several materials"): each pair's single-pair fit, one block each.
    if (!o.out.plot.empty()) throw io::InputError("--plot", "not drawn for a TARGET with pairs (fit one pair to plot it)");
    io::PairsFitHooks h;
    h.prepare = [&](io::Target& t) { prepare(t, o); };
    h.fit_one = [&](io::Target t) { return fit_prepared(std::move(t), o, false); };
    h.started = [&](const io::PairTarget& p) {
      if (!o.out.quiet) std::cerr << "fit: pair \"" << p.name << "\" (types " << p.i << ", " << p.j << ")\n";
    };
    h.progress = [&](long budget) { return progress_printer(o.out, budget); };
    h.report = [&](const io::PairTarget& p, const fit::FitResult& r) {
      if (o.out.quiet) return;
      std::cerr << "fit: pair \"" << p.name << "\" in the joint fit (shared parameters first):\n";
      report(r);
    };
    nlohmann::json j = io::fit_pairs(doc, h);
    if (o.export_code) {
      try {  // after the fits: a refused export (a continuum pair, another dt) must not lose them
        j["export"] = {{"code", *o.export_code}, {"text", io::export_pairs(j, *o.export_code, {})}};
      } catch (const std::exception& e) {
        std::cerr << "fit: warning: --export " << *o.export_code << " not written: " << e.what() << "\n";
      }
    }
    emit(o.out, dump(j));
  });
}

}  // namespace luding::cli
