// The command table (command.hpp): every command, its input and its options, declared once.
#include <stdexcept>

#include "app/command.hpp"
#include "app/runs.hpp"
#include "dem/exports.hpp"
#include "engine/pool.hpp"
#include "fit/optimizer.hpp"
#include "io/target.hpp"

namespace luding::app {

namespace {
// The solver overrides of collide, sweep, fit and restitution (docs/cli.md "Solver").
std::vector<Option> solver_options() {
  return {
      {.key = "method", .kind = OptionKind::text,
       .help = "Solver: auto, exact, verlet or a GSL stepper (rk8pd, rkf45, msbdf, ...)"},
      {.key = "rel_tol", .kind = OptionKind::real, .help = "GSL relative tolerance (scaled variables)"},
      {.key = "abs_tol", .kind = OptionKind::real, .help = "GSL absolute tolerance (scaled variables)"},
  };
}

Option threads_option() {
  return {.key = "threads", .kind = OptionKind::integer, .help = "Worker threads (default: all cores)", .lo = 0,
          .hi = engine::kMaxThreads, .range_note = " (0 or None: all cores)", .python_positional = true};
}

std::vector<Option> with_solver(std::vector<Option> o) {
  for (Option& s : solver_options()) o.push_back(std::move(s));
  return o;
}

std::vector<Command> build() {
  std::vector<Command> t;
  t.push_back({.name = "curve", .summary = "Quasi-static force-overlap curve along the case's `path`",
               .input = {InputKind::document, "case", "CASE.json"},
               .options = {{.key = "points", .kind = OptionKind::integer,
                            .help = "Dense points per vertex interval (0: vertices only)", .lo = 0,
                            .hi = kMaxCurveDensity, .python_positional = true, .fallback = 0}},
               .csv = true, .plot = true, .streams = true, .run = run_curve});
  t.push_back({.name = "collide", .summary = "One two-body collision at the case's `impact`",
               .input = {InputKind::document, "case", "CASE.json"},
               .options = with_solver({{.key = "trajectory", .kind = OptionKind::flag,
                                        .help = "Also give the trajectory (t, overlap, rate, force, branch) as arrays",
                                        .surface = Surface::python}}),
               .csv = true, .plot = true,
               .footer = "--csv writes the trajectory (t, overlap, rate, force, branch) instead of the JSON result.",
               .run = run_collide});
  t.push_back({.name = "sweep", .summary = "Collisions over the case's `sweep.velocities`, with sticking windows",
               .input = {InputKind::document, "case", "CASE.json"},
               .options = with_solver({threads_option(),
                                       {.key = "events", .kind = OptionKind::flag,
                                        .help = "Keep the event list of every point"}}),
               .csv = true, .plot = true, .streams = true, .long_running = true, .run = run_sweep});
  t.push_back(
      {.name = "fit",
       .summary = "Calibrate k1, kp, kc, phi_f (and f0) to restitution, pull-off and contact-time data (TARGET.json)",
       .input = {InputKind::document, "target", "TARGET.json"},
       .options = with_solver(
           {{.key = "algorithm", .kind = OptionKind::text,
             .help = "Optimizer pipeline: auto (= " + fit::auto_algorithm() +
                     "), or stages joined by '+' (direct_l, crs2, mlsl_lds, isres, ... then sbplx, bobyqa, "
                     "neldermead, ...)"},
            {.key = "max_evaluations", .kind = OptionKind::integer, .help = "Objective evaluations over all stages",
             .lo = io::kMinEvaluations, .hi = io::kMaxEvaluations},
            {.key = "seed", .kind = OptionKind::integer, .help = "Seed of the stochastic stages (nlopt::srand)",
             .lo = 0, .hi = 0xFFFFFFFFll},
            {.key = "export", .kind = OptionKind::choice,
             .help = "Add \"export\": {code, text}: the fitted parameters as input for that DEM code",
             .surface = Surface::cli, .choices = dem::export_targets}}),
       .plot = true, .long_running = true, .run = run_fit});
  t.push_back({.name = "synth",
               .summary = "Synthetic TARGET.json for `fit` from known parameters (velocities, preloads, noise "
                          "sigma, seed in SPEC.json)",
               .input = {InputKind::document, "spec", "SPEC.json"},
               .options = {{.key = "noise", .kind = OptionKind::toggle, .help = "on|off: override synth.noise"},
                           {.key = "seed", .kind = OptionKind::integer, .help = "Override synth.seed", .lo = 0}},
               .run = run_synth});
  t.push_back({.name = "check",
               .summary = "Compare every reference file in DIR with a fresh run; exit 1 on a mismatch",
               .input = {InputKind::directory, "dir", "Directory of reference files (default: reference)", false,
                         "reference"},
               .options = {{.key = "regenerate", .kind = OptionKind::flag,
                            .help = "Recompute and rewrite the expected values of every file"},
                           {.key = "verbose", .kind = OptionKind::flag, .help = "List every file checked",
                            .flag_name = "-v,--verbose"}},
               .surface = Surface::cli, .output = false, .run = run_check});
  t.push_back({.name = "params",
               .summary = "Print the contact parameter table (names, symbols, units, restrictions)",
               .output = false, .run = run_params});
  t.push_back({.name = "export",
               .summary = "Ready-to-paste input for a DEM code from a CASE.json or a fit result",
               .input = {InputKind::document, "file", "CASE.json or a `fit` result", true, "", "result_or_case"},
               .options = {{.key = "to", .kind = OptionKind::choice, .help = "Target code",
                            .choices = dem::export_targets, .python_name = "code", .python_positional = true,
                            .required = true},
                           {.key = "dt", .kind = OptionKind::real,
                            .help = "Time step [s]; needed when it is not the fit's (the shift in e is then "
                                    "replayed and stated)"}},
               .footer = export_footer(), .run = run_export});
  t.push_back({.name = "verify",
               .summary = "Run a fit's export in the real DEM code and compare with the replay",
               .input = {InputKind::file, "result", "A `fit` result (or a CASE.json with impact)"},
               .options = {{.key = "code", .kind = OptionKind::text,  // checked by verify, naming the codes
                            .help = "Real code: liggghts-luding, liggghts-hysteresis or yade", .required = true},
                           {.key = "executable", .kind = OptionKind::text,
                            .help = "The code's executable (default: liggghts / yade on PATH)"},
                           {.key = "phases", .kind = OptionKind::integer, .help = "Start gaps per velocity (k/N v0 dt)",
                            .lo = 1, .hi = 4096, .fallback = 8},
                           {.key = "dt", .kind = OptionKind::real,
                            .help = "Time step [s] (default: the fit's dem.dt; t_c/50 on kp for a continuum fit)"},
                           {.key = "jobs", .kind = OptionKind::integer, .help = "Real runs at a time", .lo = 1,
                            .hi = engine::kMaxThreads, .fallback = 2},
                           {.key = "time_limit", .kind = OptionKind::real, .help = "Seconds per real run",
                            .fallback = 600},
                           {.key = "keep", .kind = OptionKind::text,
                            .help = "Keep the scripts and logs in this directory"}},
               .surface = Surface::cli, .plot = true,
               .footer = "Exit 1 when a real run's e differs from the replay's by more than 1e-8 (relative). "
                         "Exit 2 when the code is not installed.",
               .run = run_verify});
  return t;
}
}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> table = build();
  return table;
}

const Command& command(std::string_view name) {
  for (const Command& c : commands())
    if (c.name == name) return c;
  throw std::out_of_range("no command " + std::string(name));
}

const Option& shared_option(std::string_view key) {
  static const std::vector<Option> shared = with_solver({threads_option()});
  for (const Option& o : shared)
    if (o.key == key) return o;
  throw std::out_of_range("no shared option " + std::string(key));
}

}  // namespace luding::app
