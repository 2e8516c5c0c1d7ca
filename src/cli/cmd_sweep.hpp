#pragma once
// `ludingcal sweep CASE.json`: restitution etc. over `sweep.velocities`, plus sticking windows.
#include <CLI/CLI.hpp>

#include "common.hpp"
#include "engine/sweep.hpp"

namespace luding::cli {

struct SweepOptions {
  std::string case_file;
  bool events = false;
  unsigned threads = 0;  // 0: all cores, at most engine::kMaxThreads
  OutputOptions out;
  SolverOverrides solver;
};

CLI::App* setup_sweep(CLI::App& app, SweepOptions& o);
int run_sweep(const SweepOptions& o);

}  // namespace luding::cli
