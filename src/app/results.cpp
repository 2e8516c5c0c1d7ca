#include "app/results.hpp"

#include <stdexcept>
#include <string>

#include "app/runs.hpp"
#include "engine/collide.hpp"
#include "io/dem.hpp"
#include "io/echo.hpp"
#include "io/result_stream.hpp"
#include "io/results.hpp"

namespace luding::app {

using namespace io;

using nlohmann::json;

json collide_result(const Case& c, model::CollisionResult* out) {
  if (c.dem.on) return dem_collide_result(c);  // docs/dialects.md "How to replay"
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
  json j = result_header("collide", c);
  json body = collision_json(r, true);
  for (auto& [key, value] : body.items()) j[key] = std::move(value);  // as update(), without copies
  j["derived"] = derived_json(c.law, c.pair);
  j["solver"]["requested"] = engine::method_name(c.solver.method);
  if (r.solver.method == std::string("verlet")) j["solver"]["dt"] = number_or_null(verlet_dt(c));
  if (out) *out = r;
  return j;
}

engine::Curve checked_curve(const Case& c, int points) {
  engine::Curve curve = engine::quasi_static_curve(c.law, c.path, 0);
  if (points <= 0) return curve;
  const std::size_t intervals = curve.vertices.size() - 1;
  if (std::size_t(points) * intervals + 1 > kMaxCurvePoints)
    throw std::invalid_argument("--points: " + std::to_string(points) + " points on each of the " +
                                std::to_string(intervals) + " vertex intervals exceed the limit of " +
                                std::to_string(kMaxCurvePoints) + " points; give fewer points or a shorter path");
  return engine::quasi_static_curve(c.law, c.path, points);
}

json curve_head(const Case& c) {
  json j = result_header("curve", c);
  j["derived"] = derived_json(c.law, c.pair);
  if (c.dem.on) {  // docs/dialects.md "How to replay": the points follow (stream_curve)
    check_dem(c);
    dem_curve_calls(c);
    j.update(dem_curve_head(c));
  }
  return j;
}

json sweep_head(const Case& c) {
  json j = result_header("sweep", c);
  if (c.dem.on) {  // a sweep with dem: the header, then the points (docs/dialects.md)
    check_dem(c);
    return j;
  }
  j["derived"] = derived_json(c.law, c.pair);
  return j;
}

json curve_result(const Case& c, int points, engine::Curve* curve_out) {
  const engine::Curve curve = checked_curve(c, points);
  std::string text;
  Output memory = Output::in_memory(text);
  stream_curve(curve, curve_head(c), false, memory, c.dem.on ? &c : nullptr);
  memory.commit();
  if (curve_out) *curve_out = curve;
  return json::parse(text);
}

json sweep_result(const Case& c, const engine::SweepOptions& options, engine::SweepResult* out) {
  engine::SweepOptions so = options;
  if (!c.sweep_angles.angles_deg.empty()) so.angles_deg = c.sweep_angles.angles_deg;  // sweep.angles
  std::string text;
  Output memory = Output::in_memory(text);
  engine::BlockSink keep;
  if (out) {
    out->velocities = c.sweep_velocities;
    out->points.clear();
    keep = [&](std::size_t, auto block) { out->points.insert(out->points.end(), block.begin(), block.end()); };
  }
  const engine::SweepSummary s =
      stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so, c.dem.on ? &c : nullptr}, sweep_head(c), false,
                   memory, keep);
  memory.commit();
  if (out) static_cast<engine::SweepSummary&>(*out) = s;
  return json::parse(text);
}

}  // namespace luding::app
