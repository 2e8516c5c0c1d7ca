#pragma once
// `ludingcal sweep CASE.json`: restitution etc. over `sweep.velocities`, plus sticking windows.
#include <CLI/CLI.hpp>

#include "common.hpp"
#include "io/command_results.hpp"

namespace luding::cli {

struct SweepOptions {
  std::string case_file;
  bool events = false;
  unsigned threads = 0;
  OutputOptions out;
  SolverOverrides solver;
};

CLI::App* setup_sweep(CLI::App& app, SweepOptions& o);
int run_sweep(const SweepOptions& o);
using io::sweep_result;  // the JSON result lives in io/ (kept reachable under its former name)

}  // namespace luding::cli
