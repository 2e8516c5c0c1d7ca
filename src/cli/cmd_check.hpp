#pragma once
// `ludingcal check [DIR]`: regression of every reference file in DIR (default reference/);
// exit 1 on any mismatch. `--regenerate` rewrites the expected values (never hand-edit them).
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "io/case.hpp"

namespace luding::cli {

struct CheckOptions {
  std::string dir = "reference";
  bool regenerate = false;
  bool verbose = false;
};

CLI::App* setup_check(CLI::App& app, CheckOptions& o);
int run_check(const CheckOptions& o);

// Commands a reference file may replay: (case, options) → the command's JSON result.
using Replay = std::function<nlohmann::json(io::Case&, const nlohmann::json& options)>;
struct ReplayEntry {
  io::Needs needs;
  Replay run;
};
std::map<std::string, ReplayEntry>& replays();

}  // namespace luding::cli
