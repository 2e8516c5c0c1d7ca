#pragma once
// The JSON result of `collide` (curve and sweep are streamed: io/result_stream.hpp) (docs/cli.md): header, the engine's result,
// `derived`. The commands and `check` call these, so both echo and report the same.
#include <nlohmann/json.hpp>

#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "io/case.hpp"
#include "model/collision.hpp"

namespace luding::io {

nlohmann::json collide_result(const Case& c, model::CollisionResult* out = nullptr);

}  // namespace luding::io
