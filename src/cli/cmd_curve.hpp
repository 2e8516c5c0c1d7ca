#pragma once
// `ludingcal curve CASE.json`: the quasi-static force–overlap curve along `path`.
#include <CLI/CLI.hpp>

#include "common.hpp"

namespace luding::cli {

struct CurveOptions {
  std::string case_file;
  int points = 0;  // dense points per vertex interval
  OutputOptions out;
};

CLI::App* setup_curve(CLI::App& app, CurveOptions& o);
int run_curve(const CurveOptions& o);

}  // namespace luding::cli
