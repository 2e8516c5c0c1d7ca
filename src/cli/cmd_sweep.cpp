#include "cmd_sweep.hpp"

#include <algorithm>

#include "dem_hooks.hpp"
#include "io/plot.hpp"
#include "io/result_stream.hpp"
#include "io/results.hpp"

namespace luding::cli {

CLI::App* setup_sweep(CLI::App& app, SweepOptions& o) {
  CLI::App* cmd = app.add_subcommand("sweep", "Collisions over the case's `sweep.velocities`, with sticking windows");
  cmd->add_option("case", o.case_file, "CASE.json")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--events", o.events, "Keep the event list of every point");
  cmd->add_option("--threads", o.threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(0u, engine::kMaxThreads, "at most " + std::to_string(engine::kMaxThreads) + " threads"));
  add_output_options(*cmd, o.out);
  add_solver_options(*cmd, o.solver);
  return cmd;
}

namespace {
// Everything of the result that precedes the points (io/result_stream.hpp streams the rest).
nlohmann::json sweep_head(const io::Case& c) {
  nlohmann::json j = result_header("sweep", c);
  j["derived"] = io::derived_json(c.law, c.pair);
  return j;
}
}  // namespace

nlohmann::json sweep_result(const io::Case& c, const engine::SweepOptions& so, engine::SweepResult* out) {
  std::string text;
  io::Output memory = io::Output::in_memory(text);
  engine::BlockSink keep;
  if (out) {
    out->velocities = c.sweep_velocities;
    out->points.clear();
    keep = [&](std::size_t, auto block) { out->points.insert(out->points.end(), block.begin(), block.end()); };
  }
  const engine::SweepSummary s =
      io::stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so}, sweep_head(c), false, memory, keep);
  memory.commit();
  if (out) static_cast<engine::SweepSummary&>(*out) = s;
  return nlohmann::json::parse(text);
}

namespace {
void plot_sweep(const std::vector<double>& v, const std::vector<double>& e,
                const std::vector<std::pair<double, double>>& windows, const std::string& title, const std::string& file) {
  io::Plot p{"normal restitution vs impact velocity", "impact velocity v_0 [m/s]", "restitution e_n", true, false, {}, {}};
  io::Series line{"e_n", "linespoints pt 7 ps 0.5 lw 2 lc rgb '#1f77b4'", {}};
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return v[a] < v[b]; });
  for (auto i : order) line.rows.push_back({v[i], e[i]});
  p.series.push_back(line);
  for (const auto& w : windows)
    p.extra.push_back("set object rect from " + std::to_string(w.first) + ", graph 0 to " + std::to_string(w.second) +
                      ", graph 1 fc rgb '#d62728' fs transparent solid 0.15 noborder behind");
  p.extra.push_back("set yrange [0:1.05]");
  io::render({p}, file, title);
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
    if (c.dem.on) return emit(o.out, dem_sweep_text(c, o.out));  // docs/dialects.md "Replay"
    // Streamed into the output as computed; a file appears (rename) only after the plot.
    io::Output out = open_output(o.out);
    std::vector<double> e;  // e(v) for the plot
    engine::BlockSink keep;
    if (!o.out.plot.empty())
      keep = [&](std::size_t, auto block) { for (const auto& r : block) e.push_back(r.restitution); };
    const engine::SweepSummary s =
        io::stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so}, sweep_head(c), o.out.csv, out, keep);
    if (!o.out.plot.empty()) plot_sweep(c.sweep_velocities, e, s.sticking_windows, c.description, o.out.plot);
    out.commit();
  });
}

}  // namespace luding::cli
