#include "dem_hooks.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cmd_export.hpp"
#include "common.hpp"
#include "dem/exports.hpp"
#include "io/dem.hpp"
#include "io/error.hpp"

namespace luding::cli {

nlohmann::json dem_collide_result(const io::Case& c) {
  if (c.solver.record_trajectory)
    throw std::invalid_argument("collide with dem: --csv and --plot are not available (the replay records no trajectory)");
  nlohmann::json j = result_header("collide", c);
  j.update(io::dem_collision_json(c));
  return j;
}

std::string dem_sweep_text(const io::Case& c, const OutputOptions& o) {
  io::check_dem(c);
  if (!o.plot.empty()) throw std::invalid_argument("sweep with dem: --plot is not available");
  nlohmann::json j = result_header("sweep", c);
  j["points"] = nlohmann::json::array();
  std::ostringstream csv;
  csv.precision(17);
  csv << "velocity,restitution,stuck,contact_time,max_overlap,max_force,exit_velocity,restitution_min,restitution_max\n";
  for (double v : c.sweep_velocities) {
    dem::PhaseSummary ps;
    nlohmann::json p = io::dem_point_json(c, v, &ps);
    p["velocity"] = v;
    csv << v << ',' << ps.mean << ',' << (ps.first.stuck ? 1 : 0) << ',' << (ps.first.stuck ? NAN : ps.first.contact_time)
        << ',' << ps.first.max_overlap << ',' << ps.first.max_force << ',' << ps.mean * v << ',' << ps.min << ','
        << ps.max << '\n';
    j["points"].push_back(p);
  }
  return o.csv ? csv.str() : dump(j);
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
