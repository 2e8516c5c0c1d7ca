#pragma once
// `ludingcal curve CASE.json`: the quasi-static force–overlap curve along `path`.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "engine/curve.hpp"
#include "io/case.hpp"

namespace luding::cli {

struct CurveOptions {
  std::string case_file;
  int points = 0;  // dense points per vertex interval
  OutputOptions out;
};

CLI::App* setup_curve(CLI::App& app, CurveOptions& o);
int run_curve(const CurveOptions& o);
// The JSON result (also used by `check`).
nlohmann::json curve_result(const io::Case& c, int points, engine::Curve* curve_out = nullptr);

}  // namespace luding::cli
