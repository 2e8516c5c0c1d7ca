#pragma once
// The `dem` branches of collide / sweep / curve and `fit --export` (docs/dialects.md), kept out of
// the command files so that each hook there is one line.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common.hpp"
#include "io/case.hpp"

namespace luding::cli {

nlohmann::json dem_collide_result(const io::Case& c);
// The sweep result (JSON, or CSV with --csv) from replays; --plot is refused.
std::string dem_sweep_text(const io::Case& c, const OutputOptions& o);
// Adds "points" and "dem" to a curve result (the continuum curve stays as it is).
void add_dem_curve(const io::Case& c, nlohmann::json& j);
// `fit --export CODE`: {"code", "text"} for the case with the fitted law.
void add_export_option(CLI::App& cmd, std::optional<std::string>& code);
nlohmann::json fitted_export(const io::Case& c, const model::LawParams& fitted, const std::string& code);

}  // namespace luding::cli
