#include "results.hpp"

#include <cmath>
#include "columns.hpp"
#include "csv_row.hpp"
#include "result_fields.hpp"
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

namespace {
// collision_json's visitor of the field table (io/result_fields.hpp).
struct DomWriter {
  const model::CollisionResult& r;
  json& j;
  void number(const ResultField& f, double x) { j[f.key] = number_or_null(x); }
  void group(const ResultField& f) {
    switch (f.group) {
      case FieldGroup::capture:
        j[f.key] = r.orbit ? json{{"kind", "orbit"}, {"overlap_low", r.orbit_low}, {"overlap_high", r.orbit_high}}
                           : json{{"kind", "rest"}, {"rest_overlap", number_or_null(r.rest_overlap)}};
        break;
      case FieldGroup::energy:
        j[f.key] = {{"impact", r.energy.impact},     {"rebound", r.energy.rebound},
                    {"plastic", r.energy.plastic},   {"viscous", r.energy.viscous},
                    {"friction", r.energy.friction}, {"left", r.energy.left}};
        if (std::string_view(r.solver.method) == "verlet") j[f.key]["note"] = kVerletEnergyNote;
        break;
      case FieldGroup::events:
        j[f.key] = json::array();
        for (const auto& e : r.events)
          j[f.key].push_back({{"t", e.t},
                              {"kind", model::event_name(e.kind)},
                              {"branch", model::branch_name(e.branch)},
                              {"overlap", e.overlap},
                              {"force", e.force}});
        break;
      case FieldGroup::separation:
        j[f.key] = json::object();
        for (const ResultField& s : kSeparationFields) j[f.key][s.key] = number_or_null(s.get(r));
        break;
      case FieldGroup::solver:
        j[f.key] = {{"method", r.solver.method},
                    {"steps", r.solver.steps},
                    {"rhs_evaluations", r.solver.rhs_evaluations},
                    {"events", r.solver.events}};
        break;
      case FieldGroup::spin_out:
        j[f.key] = {number_or_null(unsigned_zero(r.spin_out_i)), number_or_null(unsigned_zero(r.spin_out_j))};
        break;
      case FieldGroup::stuck: j[f.key] = r.stuck; break;
      case FieldGroup::velocity:
      case FieldGroup::angle:
      case FieldGroup::none: break;
    }
  }
};
}  // namespace

json collision_json(const model::CollisionResult& r, bool with_events) {
  json j = json::object();
  visit_result(r, {with_events, false, false}, DomWriter{r, j});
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
