#pragma once
// `ludingcal fit TARGET.json`: calibrate the free parameters (k1, kp, kc, φf, f0) to measured
// restitution, pull-off and contact-time data (docs/fit.md).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common.hpp"
#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::cli {

struct FitCommandOptions {
  std::string target_file;
  OutputOptions out;
  SolverOverrides solver;
  std::optional<std::string> algorithm;
  std::optional<long> max_evaluations;
  std::optional<unsigned> seed;
  std::optional<std::string> export_code;  // --export CODE (docs/dialects.md "Exports")
};

CLI::App* setup_fit(CLI::App& app, FitCommandOptions& o);
int run_fit(const FitCommandOptions& o);

// The fit problem of a TARGET.json: the case's law as base, engine residuals for the data,
// fixed ratios and eq. (10) damping following a fitted k1 (also used by `synth`).
fit::Problem build_problem(const io::Target& t);
fit::FitOptions fit_options(const io::OptimizerSettings& s);

}  // namespace luding::cli
