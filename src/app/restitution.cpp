#include "app/restitution.hpp"

#include "app/runs.hpp"
#include "engine/collide.hpp"
#include "engine/pool.hpp"
#include "io/budget.hpp"
#include "io/dem.hpp"
#include "io/json_read.hpp"

namespace luding::app {

std::vector<double> restitution(const Request& r, const std::vector<double>& velocities) {
  const io::Case cs = read_case(r, io::Needs{.mass = true}, true);  // checked, even for no velocities
  io::check_dem(cs);  // with dem: the replay, through engine::collide (method dem:<code>)
  if (velocities.empty()) return {};
  const std::vector<double> v = io::parse_velocity_list(nlohmann::json(velocities), "velocities");  // the sweep's checks
  io::budget::check_case(cs, v);  // dem / verlet work over these velocities (docs/cli.md "Work budget")
  std::vector<double> e(v.size());
  engine::parallel_for(v.size(), unsigned(r.values.integer("threads").value_or(0)), [&](std::size_t i) {
    model::Scene s = cs.scene;
    s.approach_speed = v[i];
    e[i] = engine::collide(cs.law, s, cs.solver).restitution;
  });
  return e;
}

}  // namespace luding::app
