#include "results.hpp"

#include <cmath>
#include "columns.hpp"
#include "csv_row.hpp"
#include "model/parameter_table.hpp"

namespace luding::io {

using nlohmann::json;

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

namespace {
json vertex_json(const engine::Vertex& v, bool with_kind) {
  json j{{"overlap", v.overlap}, {"force", v.force}, {"f_hys", v.f_hys}, {"branch", model::branch_name(v.branch)}};
  if (with_kind) j["kind"] = engine::vertex_kind_name(v.kind), j["delta_max"] = v.delta_max;
  return j;
}
}  // namespace

json curve_json(const engine::Curve& c) {
  json out{{"vertices", json::array()}};
  for (const auto& v : c.vertices) out["vertices"].push_back(vertex_json(v, true));
  if (!c.points.empty()) {
    out["points"] = json::array();
    for (const auto& v : c.points) out["points"].push_back(vertex_json(v, false));
  }
  return out;
}

json derived_json(const model::LawParams& p, const model::Pair& pair) {
  json j{{"delta_star", model::delta_star(p)},
         {"delta_c", p.delta_c},
         {"m_eff", number_or_null(pair.m_eff)},
         {"r_eff", pair.r_eff}};
  for (const auto& row : model::kParameters)  // every law field of the table, by symbol
    if (row.field) j[row.symbol] = p.*(row.field);
  return j;
}

json collision_json(const model::CollisionResult& r, bool with_events) {
  json j{{"restitution", r.restitution},
         {"stuck", r.stuck},
         {"contact_time", number_or_null(r.contact_time)},
         {"max_overlap", r.max_overlap},
         {"max_force", r.max_force},
         {"residual_overlap", r.residual_overlap},
         {"exit_velocity", r.exit_velocity},
         {"restitution_tangential", number_or_null(r.restitution_tangential)},
         {"energy",
          {{"impact", r.energy.impact},
           {"rebound", r.energy.rebound},
           {"plastic", r.energy.plastic},
           {"viscous", r.energy.viscous},
           {"friction", r.energy.friction},
           {"left", r.energy.left}}},
         {"solver",
          {{"method", r.solver.method},
           {"steps", r.solver.steps},
           {"rhs_evaluations", r.solver.rhs_evaluations},
           {"events", r.solver.events}}}};
  if (std::string_view(r.solver.method) == "verlet") j["energy"]["note"] = kVerletEnergyNote;
  if (std::isfinite(r.spin_out_i)) j["spin_out"] = {number_or_null(r.spin_out_i), number_or_null(r.spin_out_j)};
  if (r.stuck) {
    j["capture"] = r.orbit ? json{{"kind", "orbit"}, {"overlap_low", r.orbit_low}, {"overlap_high", r.orbit_high}}
                           : json{{"kind", "rest"}, {"rest_overlap", number_or_null(r.rest_overlap)}};
  }
  if (with_events) {
    j["events"] = json::array();
    for (const auto& e : r.events)
      j["events"].push_back({{"t", e.t},
                             {"kind", model::event_name(e.kind)},
                             {"branch", model::branch_name(e.branch)},
                             {"overlap", e.overlap},
                             {"force", e.force}});
  }
  return j;
}

std::string trajectory_csv(const model::CollisionResult& r) {
  // Oblique runs carry a tangential part per sample (model::TangentialSample); head-on none.
  const bool oblique = !r.tangential_trajectory.empty() && r.tangential_trajectory.size() == r.trajectory.size();
  std::string s =
      oblique ? csv_header(kTrajectoryColumns, kTangentialTrajectoryColumns) : csv_header(kTrajectoryColumns);
  CsvRow row(s);
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& x = r.trajectory[i];
    row << x.t << x.overlap << x.rate << x.force << model::branch_name(x.branch);
    if (oblique) {
      const auto& u = r.tangential_trajectory[i];
      row << u.displacement << u.velocity << u.force;
    }
    row.end();
  }
  return s;
}
}  // namespace luding::io
