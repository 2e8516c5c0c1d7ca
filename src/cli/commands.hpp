#pragma once
// The one registration table of subcommands.
#include <CLI/CLI.hpp>

#include "cmd_check.hpp"
#include "cmd_curve.hpp"

namespace luding::cli {

struct Commands {
  CurveOptions curve;
  CheckOptions check;
  CLI::App* curve_cmd = nullptr;
  CLI::App* check_cmd = nullptr;
  CLI::App* params_cmd = nullptr;
};

void prepare_libraries();  // library-wide settings once at start (GSL error handler off)
void setup_all(CLI::App& app, Commands& c);
int run_selected(const Commands& c);

}  // namespace luding::cli
