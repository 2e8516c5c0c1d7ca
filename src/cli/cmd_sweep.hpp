#pragma once
// `ludingcal sweep CASE.json`: restitution etc. over `sweep.velocities`, plus sticking windows.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "engine/sweep.hpp"
#include "io/case.hpp"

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
// The JSON result, read back from the streamed text (used by `check` and the Python module);
// `out`, when given, also receives every point.
nlohmann::json sweep_result(const io::Case& c, const engine::SweepOptions& so, engine::SweepResult* out = nullptr);

}  // namespace luding::cli
