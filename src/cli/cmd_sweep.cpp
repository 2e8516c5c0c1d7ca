#include "cmd_sweep.hpp"

#include <algorithm>
#include <sstream>

#include "dem_hooks.hpp"
#include "io/plot.hpp"
#include "io/results.hpp"

namespace luding::cli {

CLI::App* setup_sweep(CLI::App& app, SweepOptions& o) {
  CLI::App* cmd = app.add_subcommand("sweep", "Collisions over the case's `sweep.velocities`, with sticking windows");
  cmd->add_option("case", o.case_file, "CASE.json")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--events", o.events, "Keep the event list of every point");
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)");
  add_output_options(*cmd, o.out);
  add_solver_options(*cmd, o.solver);
  return cmd;
}

nlohmann::json sweep_result(const io::Case& c, const engine::SweepOptions& so, engine::SweepResult* out) {
  if (c.dem.on) return dem_sweep_result(c, out);  // docs/dialects.md "Replay"
  engine::SweepResult r = engine::sweep(c.law, c.scene, c.sweep_velocities, c.solver, so);
  nlohmann::json j = result_header("sweep", c);
  j["points"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    nlohmann::json p = io::collision_json(r.points[i], so.keep_events);
    p["velocity"] = r.velocities[i];
    j["points"].push_back(p);
  }
  j["sticking_windows"] = nlohmann::json::array();
  for (const auto& w : r.sticking_windows) j["sticking_windows"].push_back({w.first, w.second});
  j["timing"] = {{"seconds", r.seconds}, {"collisions", r.collisions}};
  j["derived"] = io::derived_json(c.law, c.pair);
  if (out) *out = std::move(r);
  return j;
}

namespace {
std::string csv(const engine::SweepResult& r) {
  std::ostringstream s;
  s.precision(17);
  s << "velocity,restitution,stuck,contact_time,max_overlap,max_force,residual_overlap,exit_velocity\n";
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const auto& p = r.points[i];
    s << r.velocities[i] << ',' << p.restitution << ',' << (p.stuck ? 1 : 0) << ',' << p.contact_time << ','
      << p.max_overlap << ',' << p.max_force << ',' << p.residual_overlap << ',' << p.exit_velocity << '\n';
  }
  return s.str();
}

void plot_sweep(const engine::SweepResult& r, const std::string& file) {
  io::Plot e{"normal restitution vs impact velocity", "impact velocity v_0 [m/s]", "restitution e_n", true, false, {}, {}};
  io::Series line{"e_n", "linespoints pt 7 ps 0.5 lw 2 lc rgb '#1f77b4'", {}};
  std::vector<std::size_t> order(r.velocities.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return r.velocities[a] < r.velocities[b]; });
  for (auto i : order) line.rows.push_back({r.velocities[i], r.points[i].restitution});
  e.series.push_back(line);
  for (const auto& w : r.sticking_windows)
    e.extra.push_back("set object rect from " + std::to_string(w.first) + ", graph 0 to " + std::to_string(w.second) +
                      ", graph 1 fc rgb '#d62728' fs transparent solid 0.15 noborder behind");
  e.extra.push_back("set yrange [0:1.05]");
  io::render({e}, file);
}
}  // namespace

int run_sweep(const SweepOptions& o) {
  return guarded([&] {
    io::Case c = io::load_case(o.case_file, io::Needs{.mass = true, .sweep = true});
    apply(o.solver, c);
    engine::SweepOptions so;
    so.threads = o.threads;
    so.keep_events = o.events;
    so.progress = [&](std::size_t done, std::size_t total) {
      progress(o.out, "sweep: collisions", done, total);
    };
    engine::SweepResult r;
    const nlohmann::json j = sweep_result(c, so, &r);
    if (!o.out.plot.empty()) plot_sweep(r, o.out.plot);
    emit(o.out, o.out.csv ? csv(r) : dump(j));
  });
}

}  // namespace luding::cli
