#include "cmd_collide.hpp"

#include <map>

#include "branch_style.hpp"
#include "engine/collide.hpp"
#include "dem_hooks.hpp"
#include "io/plot.hpp"
#include "io/results.hpp"

namespace luding::cli {

CLI::App* setup_collide(CLI::App& app, CollideOptions& o) {
  CLI::App* cmd = app.add_subcommand("collide", "One two-body collision at the case's `impact`");
  cmd->add_option("case", o.case_file, "CASE.json")->required()->check(CLI::ExistingFile);
  add_output_options(*cmd, o.out);
  add_solver_options(*cmd, o.solver);
  cmd->footer("--csv writes the trajectory (t, overlap, rate, force, branch) instead of the JSON result.");
  return cmd;
}

nlohmann::json collide_result(const io::Case& c, model::CollisionResult* out) {
  if (c.dem.on) return dem_collide_result(c);  // docs/dialects.md "Replay"
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);
  nlohmann::json j = result_header("collide", c);
  j.update(io::collision_json(r, true));
  j["derived"] = io::derived_json(c.law, c.pair);
  j["solver"]["requested"] = c.solver.method;
  if (out) *out = r;
  return j;
}

namespace {
// Two panels: the force–overlap loop of the collision, and δ(t), coloured by branch.
void plot_collision(const model::CollisionResult& r, const std::string& file) {
  io::Plot loop{"force-overlap loop of the collision", "overlap {/Symbol d} [m]", "normal force F_n [N]", false, false, {}, {}};
  io::Plot time{"overlap history", "time t [s]", "overlap {/Symbol d} [m]", false, false, {}, {}};
  std::map<model::Branch, std::size_t> index;
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    const auto& a = r.trajectory[i];
    const auto& b = r.trajectory[i + 1];
    if (!index.count(a.branch)) {
      index[a.branch] = loop.series.size();
      loop.series.push_back({model::branch_name(a.branch), branch_style(a.branch), {}});
      time.series.push_back({model::branch_name(a.branch), branch_style(a.branch), {}});
    }
    const std::size_t k = index[a.branch];
    loop.series[k].rows.insert(loop.series[k].rows.end(), {{a.overlap, a.force}, {b.overlap, b.force}, {}});
    time.series[k].rows.insert(time.series[k].rows.end(), {{a.t, a.overlap}, {b.t, b.overlap}, {}});
  }
  io::Series ev{"events", "points pt 7 ps 0.7 lc rgb 'black'", {}};
  for (const auto& e : r.events) ev.rows.push_back({e.t, e.overlap});
  time.series.push_back(ev);
  loop.extra.push_back("set xzeroaxis lt -1");
  io::render({loop, time}, file);
}
}  // namespace

int run_collide(const CollideOptions& o) {
  return guarded([&] {
    io::Case c = io::load_case(o.case_file, io::Needs{.mass = true, .impact = true});
    apply(o.solver, c);
    c.solver.record_trajectory = !o.out.plot.empty() || o.out.csv;
    model::CollisionResult r;
    const nlohmann::json j = collide_result(c, &r);
    if (!o.out.plot.empty()) plot_collision(r, o.out.plot);
    emit(o.out, o.out.csv ? io::trajectory_csv(r) : dump(j));
  });
}

}  // namespace luding::cli
