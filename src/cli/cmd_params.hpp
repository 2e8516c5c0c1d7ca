#pragma once
// `ludingcal params`: the parameter table (names, symbols, units, restrictions) as Markdown.
#include <CLI/CLI.hpp>

namespace luding::cli {

CLI::App* setup_params(CLI::App& app);
int run_params();

}  // namespace luding::cli
