#pragma once
// `ludingcal fit TARGET.json`: calibrate the free parameters (k1, kp, kc, φf, f0) to measured
// restitution, pull-off and contact-time data (docs/fit.md).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common.hpp"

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

}  // namespace luding::cli
