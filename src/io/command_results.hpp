#pragma once
// The JSON result of each case command (docs/cli.md): header, the engine's result,
// `derived`. The commands and `check` call these, so both echo and report the same.
#include <nlohmann/json.hpp>

#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "io/case.hpp"
#include "model/collision.hpp"

namespace luding::io {

nlohmann::json curve_result(const Case& c, int points, engine::Curve* curve_out = nullptr);
nlohmann::json collide_result(const Case& c, model::CollisionResult* out = nullptr);
nlohmann::json sweep_result(const Case& c, const engine::SweepOptions& so, engine::SweepResult* out = nullptr);

}  // namespace luding::io
