#include "command_results.hpp"

#include "echo.hpp"
#include "engine/collide.hpp"
#include "results.hpp"

namespace luding::io {

using nlohmann::json;

json curve_result(const Case& c, int points, engine::Curve* curve_out) {
  const engine::Curve curve = engine::quasi_static_curve(c.law, c.path, points);
  json j = result_header("curve", c);
  j.update(curve_json(curve));
  j["derived"] = derived_json(c.law, c.pair);
  if (curve_out) *curve_out = curve;
  return j;
}

json collide_result(const Case& c, model::CollisionResult* out) {
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
  json j = result_header("collide", c);
  j.update(collision_json(r, true));
  j["derived"] = derived_json(c.law, c.pair);
  j["solver"]["requested"] = c.solver.method;
  if (r.solver.method == std::string("verlet")) j["solver"]["dt"] = number_or_null(verlet_dt(c));
  if (out) *out = r;
  return j;
}

json sweep_result(const Case& c, const engine::SweepOptions& so, engine::SweepResult* out) {
  engine::SweepResult r = engine::sweep(c.law, c.scene, c.sweep_velocities, c.solver, so);
  json j = result_header("sweep", c);
  j["points"] = json::array();
  const double dt = verlet_dt(c);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    json p = collision_json(r.points[i], so.keep_events);
    p["velocity"] = r.velocities[i];
    if (r.points[i].solver.method == std::string("verlet")) p["solver"]["dt"] = number_or_null(dt);
    j["points"].push_back(p);
  }
  j["sticking_windows"] = json::array();
  for (const auto& w : r.sticking_windows) j["sticking_windows"].push_back({w.first, w.second});
  j["timing"] = {{"seconds", r.seconds}, {"collisions", r.collisions}};
  j["derived"] = derived_json(c.law, c.pair);
  if (out) *out = std::move(r);
  return j;
}

}  // namespace luding::io
