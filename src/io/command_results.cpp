#include "command_results.hpp"

#include "echo.hpp"
#include "engine/collide.hpp"
#include "results.hpp"

namespace luding::io {

using nlohmann::json;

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

}  // namespace luding::io
