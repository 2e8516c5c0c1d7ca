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

namespace luding::cli {

struct Commands {
  CurveOptions curve;
  CheckOptions check;
  CollideOptions collide;
  SweepOptions sweep;
  FitCommandOptions fit;
  SynthOptions synth;
  ExportOptions export_;
  CLI::App* curve_cmd = nullptr;
  CLI::App* collide_cmd = nullptr;
  CLI::App* sweep_cmd = nullptr;
  CLI::App* fit_cmd = nullptr;
  CLI::App* synth_cmd = nullptr;
  CLI::App* check_cmd = nullptr;
  CLI::App* params_cmd = nullptr;
  CLI::App* export_cmd = nullptr;
};

void setup_all(CLI::App& app, Commands& c);
int run_selected(const Commands& c);

}  // namespace luding::cli
