#include "echo.hpp"

#include <cmath>

#include "model/parameter_table.hpp"
#include "model/time_step.hpp"
#include "results.hpp"

namespace luding::io {

using nlohmann::json;

double verlet_dt(const Case& c) {
  if (c.solver.method.family != engine::MethodFamily::verlet) return NAN;
  return model::fixed_step(c.solver.dt, c.solver.steps_per_period, c.pair.m_eff, c.law.kp);
}

json to_json(const Case& c) {
  json j = c.resolved;
  const model::LawParams& p = c.law;
  json& contact = j["contact"];
  for (const auto& row : model::kParameters)  // every law field of the table, by symbol
    if (row.field) contact[row.symbol] = p.*(row.field);
  contact.update(json{{"delta_c", p.delta_c}, {"delta_star", model::delta_star(p)}});
  j["pair"] = {{"m_eff", c.pair.m_eff}, {"r_eff", c.pair.r_eff}};
  j["solver"] = {
      {"method", engine::method_name(c.solver.method)}, {"rel_tol", c.solver.rel_tol}, {"abs_tol", c.solver.abs_tol}};
  if (c.solver.method.family == engine::MethodFamily::verlet) j["solver"]["dt"] = number_or_null(verlet_dt(c));
  return j;
}

json result_header(const std::string& command, const Case& c) {
  json j = json::object();  // members moved in: an initializer list would copy the echo
  j["ludingcal"] = {{"version", LUDINGCAL_VERSION}, {"command", command}};
  j["configuration"] = to_json(c);
  if (!c.notes.empty()) j["notes"] = c.notes;
  return j;
}

}  // namespace luding::io
