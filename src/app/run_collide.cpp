// `collide CASE.json` (docs/cli.md): one two-body collision; with `dem`, the code's replay.
#include "app/results.hpp"
#include "app/runs.hpp"
#include "io/command_plots.hpp"
#include "io/results.hpp"

namespace luding::app {

Reply run_collide(const Request& r) {
  io::Case c = read_case(r, io::Needs{.mass = true, .impact = true}, true);
  c.solver.record_trajectory = r.keep_dense || !r.plot.empty() || r.csv;
  Reply out;
  out.doc = collide_result(c, &out.collision);  // with dem: the replay (docs/dialects.md)
  if (!r.plot.empty()) io::plot_collision(out.collision, c.description, r.plot);
  if (r.csv) out.text = io::trajectory_csv(out.collision);
  return out;
}

}  // namespace luding::app
