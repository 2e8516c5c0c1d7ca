#include "cmd_fit.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "fit/targets.hpp"
#include "dem_hooks.hpp"
#include "fit_report.hpp"
#include "io/plot.hpp"

namespace luding::cli {

CLI::App* setup_fit(CLI::App& app, FitCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("fit", "Calibrate k1, kp, kc, phi_f (and f0) to restitution, pull-off and "
                                            "contact-time data (TARGET.json)");
  cmd->add_option("target", o.target_file, "TARGET.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--algorithm", o.algorithm,
                  "Optimizer pipeline: auto (= " + fit::auto_algorithm() + "), or stages joined by '+' "
                  "(direct_l, crs2, mlsl_lds, isres, ... then sbplx, bobyqa, neldermead, ...)");
  cmd->add_option("--max-evaluations", o.max_evaluations, "Objective evaluations over all stages")
      ->check(CLI::Range(10L, 100000000L));
  cmd->add_option("--seed", o.seed, "Seed of the stochastic stages (nlopt::srand)");
  add_export_option(*cmd, o.export_code);
  add_solver_options(*cmd, o.solver);
  add_output_options(*cmd, o.out, false);
  return cmd;
}

fit::Problem build_problem(const io::Target& t) {
  fit::Problem p;
  p.base = t.c.law;
  for (const auto& f : t.free) {
    fit::FreeParameter q;
    q.param = *fit::param_from_symbol(f.symbol);
    q.lo = f.lo;
    q.hi = f.hi;
    q.start = f.start;
    if (f.scale) q.scale = *f.scale == "log" ? fit::Scale::log : *f.scale == "linear" ? fit::Scale::linear
                                                                                       : fit::Scale::shifted_log;
    p.free.push_back(q);
  }
  const model::Pair& pair = t.c.pair;
  for (std::size_t i = 0; i < t.restitution.size(); ++i) {
    const auto& d = t.restitution[i];
    p.residuals.push_back(std::make_shared<fit::RestitutionTarget>(int(i), d.velocity, d.value, d.sigma, pair, t.c.solver));
  }
  for (std::size_t i = 0; i < t.pull_off.size(); ++i) {
    const auto& d = t.pull_off[i];
    engine::Preload load;
    load.force = d.preload_force;
    load.overlap = d.preload_overlap;
    p.residuals.push_back(std::make_shared<fit::PullOffTarget>(int(i), load, d.value, d.sigma));
  }
  for (std::size_t i = 0; i < t.contact_time.size(); ++i) {
    const auto& d = t.contact_time[i];
    p.residuals.push_back(std::make_shared<fit::ContactTimeTarget>(int(i), d.velocity, d.value, d.sigma, pair, t.c.solver));
  }
  std::vector<fit::Param> fitted;
  for (const auto& f : p.free) fitted.push_back(f.param);
  p.derive = fit::derive_fixed({t.kp_ratio, t.kc_ratio, t.restitution_coefficient}, pair, fitted);
  p.m_eff = pair.m_eff;
  return p;
}

fit::FitOptions fit_options(const io::OptimizerSettings& s) {
  fit::FitOptions o;
  o.optimizer.algorithm = s.algorithm;
  o.optimizer.max_evaluations = s.max_evaluations;
  o.optimizer.seed = s.seed;
  if (s.starts) o.optimizer.starts = *s.starts;
  if (s.global_fraction) o.optimizer.global_fraction = *s.global_fraction;
  return o;
}

namespace {
// Progress on stderr, at most every 0.2 s: stage, evaluations, best objective.
std::function<void(const fit::Progress&)> progress_printer(const OutputOptions& out, long budget) {
  if (out.quiet) return {};
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [last, budget](const fit::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(200) && p.evaluations < budget) return;
    *last = now;
    std::fprintf(stderr, "\rfit: %-40.40s evaluations %6ld/%ld  best objective %.6g   ", p.stage.c_str(),
                 p.evaluations, budget, p.best);
  };
}
}  // namespace

int run_fit(const FitCommandOptions& o) {
  return guarded([&] {
    const std::string ext = o.out.plot.size() >= 4 ? o.out.plot.substr(o.out.plot.size() - 4) : "";
    if (!o.out.plot.empty() && ext != ".svg" && ext != ".png")
      throw std::invalid_argument("--plot: file must end in .svg or .png, got " + o.out.plot);
    io::Target t = io::load_target(o.target_file);
    refuse_dem_fit(t.c);  // issue 10 item 4 (dt-aware fit) is not implemented: refused, not ignored
    apply(o.solver, t.c);
    if (o.algorithm) t.optimizer.algorithm = *o.algorithm;
    if (o.max_evaluations) t.optimizer.max_evaluations = *o.max_evaluations;
    if (o.seed) t.optimizer.seed = *o.seed;
    fit::FitOptions fo = fit_options(t.optimizer);
    fo.optimizer.progress = progress_printer(o.out, fo.optimizer.max_evaluations);
    const fit::FitResult r = fit::fit(build_problem(t), fo);
    if (!o.out.quiet) {
      std::fprintf(stderr, "\rfit: %s after %ld evaluations, objective %.6g, %.3f s%30s\n",
                   r.converged ? "converged" : "NOT converged", r.evaluations, r.objective, r.optimizer.seconds, "");
      for (const auto& w : r.warnings) std::cerr << "fit: warning: " << w << "\n";
    }
    nlohmann::json j = fit_json(t, r, fo.optimizer.max_evaluations, fo.optimizer.seed);
    if (o.export_code) j["export"] = fitted_export(t.c, r.law, *o.export_code);
    if (!o.out.plot.empty()) {
      if (io::gnuplot_available()) plot_fit(t, r, o.out.plot);
      else std::cerr << "ludingcal: --plot skipped: gnuplot not found (apt-get install gnuplot-nox)\n";
    }
    emit(o.out, dump(j));
  });
}

}  // namespace luding::cli
