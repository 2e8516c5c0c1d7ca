#pragma once
// `ludingcal collide CASE.json`: one two-body collision at `impact`.
#include <CLI/CLI.hpp>

#include "common.hpp"
#include "io/command_results.hpp"

namespace luding::cli {

struct CollideOptions {
  std::string case_file;
  OutputOptions out;
  SolverOverrides solver;
};

CLI::App* setup_collide(CLI::App& app, CollideOptions& o);
int run_collide(const CollideOptions& o);
using io::collide_result;  // the JSON result lives in io/ (kept reachable under its former name)

}  // namespace luding::cli
