#pragma once
// `ludingcal collide CASE.json`: one two-body collision at `impact`.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "io/case.hpp"
#include "model/collision.hpp"

namespace luding::cli {

struct CollideOptions {
  std::string case_file;
  OutputOptions out;
  SolverOverrides solver;
};

CLI::App* setup_collide(CLI::App& app, CollideOptions& o);
int run_collide(const CollideOptions& o);
nlohmann::json collide_result(const io::Case& c, model::CollisionResult* out = nullptr);

}  // namespace luding::cli
