#pragma once
// The one registration table of subcommands.
#include <CLI/CLI.hpp>

#include "cmd_check.hpp"
#include "cmd_collide.hpp"
#include "cmd_curve.hpp"
#include "cmd_export.hpp"
#include "cmd_fit.hpp"
#include "cmd_sweep.hpp"
#include "cmd_synth.hpp"
#include "cmd_verify.hpp"

namespace luding::cli {

struct Commands {
  CurveOptions curve;
  CheckOptions check;
  CollideOptions collide;
  SweepOptions sweep;
  FitCommandOptions fit;
  SynthOptions synth;
  ExportOptions export_;
  VerifyCmdOptions verify;
  CLI::App* curve_cmd = nullptr;
  CLI::App* collide_cmd = nullptr;
  CLI::App* sweep_cmd = nullptr;
  CLI::App* fit_cmd = nullptr;
  CLI::App* synth_cmd = nullptr;
  CLI::App* check_cmd = nullptr;
  CLI::App* params_cmd = nullptr;
  CLI::App* export_cmd = nullptr;
  CLI::App* verify_cmd = nullptr;
};

void setup_all(CLI::App& app, Commands& c);
// argv[1] that is neither an option nor a command: the message names the commands and the closest
// one ("did you mean"); empty when argv[1] is fine (CLI11 then parses as usual).
std::string unknown_command(const CLI::App& app, int argc, const char* const* argv);
int run_selected(const Commands& c);

}  // namespace luding::cli
