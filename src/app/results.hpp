#pragma once
// The results of `collide`, `curve` and `sweep` (docs/cli.md): header, the engine's result,
// `derived`. Curve and sweep are streamed (io/result_stream.hpp); the *_result functions read the
// streamed text back into a document. The command table's runs and `check` call these, so all
// echo and report the same.
#include <nlohmann/json.hpp>

#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "io/case.hpp"
#include "model/collision.hpp"

namespace luding::app {

using io::Case;

nlohmann::json collide_result(const Case& c, model::CollisionResult* out = nullptr);

// The quasi-static curve along the case's path; std::invalid_argument beyond kMaxCurvePoints
// (app/runs.hpp).
engine::Curve checked_curve(const Case& c, int points);

// Everything of a curve / sweep result that precedes the points (result_stream.hpp streams the
// rest); a curve with `dem` also holds the replayed points (docs/dialects.md "Quasi-static replay").
nlohmann::json curve_head(const Case& c);
nlohmann::json sweep_head(const Case& c);

// The JSON results, read back from the streamed text (`check`, the Python module); `curve_out`
// / `out`, when given, also receive the curve / every point of the sweep.
nlohmann::json curve_result(const Case& c, int points, engine::Curve* curve_out = nullptr);
nlohmann::json sweep_result(const Case& c, const engine::SweepOptions& so, engine::SweepResult* out = nullptr);

}  // namespace luding::app
