#pragma once
// `ludingcal curve CASE.json`: the quasi-static force–overlap curve along `path`.
#include <CLI/CLI.hpp>

#include "common.hpp"
#include "io/command_results.hpp"

namespace luding::cli {

struct CurveOptions {
  std::string case_file;
  int points = 0;  // dense points per vertex interval
  OutputOptions out;
};

CLI::App* setup_curve(CLI::App& app, CurveOptions& o);
int run_curve(const CurveOptions& o);
using io::curve_result;  // the JSON result lives in io/ (kept reachable under its former name)

}  // namespace luding::cli
