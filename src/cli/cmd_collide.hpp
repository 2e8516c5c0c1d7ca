#pragma once
// `ludingcal collide CASE.json`: one two-body collision at `impact`.
#include <CLI/CLI.hpp>

#include "common.hpp"

namespace luding::cli {

struct CollideOptions {
  std::string case_file;
  OutputOptions out;
  SolverOverrides solver;
};

CLI::App* setup_collide(CLI::App& app, CollideOptions& o);
int run_collide(const CollideOptions& o);

}  // namespace luding::cli
