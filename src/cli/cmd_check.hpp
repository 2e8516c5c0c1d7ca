#pragma once
// `ludingcal check [DIR]`: regression of every reference file in DIR (default reference/);
// exit 1 on any mismatch. `--regenerate` rewrites the expected values (never hand-edit them).
#include <CLI/CLI.hpp>
#include <string>

namespace luding::cli {

struct CheckOptions {
  std::string dir = "reference";
  bool regenerate = false;
  bool verbose = false;
};

CLI::App* setup_check(CLI::App& app, CheckOptions& o);
int run_check(const CheckOptions& o);

}  // namespace luding::cli
