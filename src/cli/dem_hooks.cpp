#include "dem_hooks.hpp"

#include <cmath>
#include <stdexcept>

#include "cmd_export.hpp"
#include "common.hpp"
#include "dem/exports.hpp"
#include "io/dem.hpp"

namespace luding::cli {

nlohmann::json dem_collide_result(const io::Case& c) {
  if (c.solver.record_trajectory)
    throw std::invalid_argument("collide with dem: --csv and --plot are not available (the replay records no trajectory)");
  nlohmann::json j = result_header("collide", c);
  j.update(io::dem_collision_json(c));
  return j;
}

nlohmann::json dem_sweep_result(const io::Case& c, engine::SweepResult* out) {
  io::check_dem(c);
  nlohmann::json j = result_header("sweep", c);
  j["points"] = nlohmann::json::array();
  engine::SweepResult r;
  for (double v : c.sweep_velocities) {
    dem::PhaseSummary ps;
    nlohmann::json p = io::dem_point_json(c, v, &ps);
    p["velocity"] = v;
    j["points"].push_back(p);
    model::CollisionResult cr;
    cr.restitution = ps.mean;
    cr.stuck = ps.first.stuck;
    cr.contact_time = ps.first.stuck ? NAN : ps.first.contact_time;
    cr.max_overlap = ps.first.max_overlap;
    cr.max_force = ps.first.max_force;
    cr.residual_overlap = NAN;
    cr.exit_velocity = ps.mean * v;
    r.velocities.push_back(v);
    r.points.push_back(cr);
    ++r.collisions;
  }
  if (out) *out = std::move(r);
  return j;
}

void add_dem_curve(const io::Case& c, nlohmann::json& j) { j.update(io::dem_curve_json(c)); }

void add_export_option(CLI::App& cmd, std::optional<std::string>& code) {
  cmd.add_option("--export", code, "Add \"export\": {code, text}: the fitted parameters as input for that DEM code")
      ->check(CLI::IsMember(dem::export_targets()));
}

nlohmann::json fitted_export(const io::Case& c, const model::LawParams& fitted, const std::string& code) {
  io::Case f = c;
  f.law = fitted;
  return {{"code", code}, {"text", export_case(f, code)}};
}

}  // namespace luding::cli
