#include "cmd_sweep.hpp"

#include <stdexcept>

#include "io/command_plots.hpp"
#include "io/command_results.hpp"
#include "io/dem.hpp"
#include "io/result_stream.hpp"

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

int run_sweep(const SweepOptions& o) {
  return guarded([&] {
    io::Case c = io::load_case(o.case_file, io::Needs{.mass = true, .sweep = true, .threads = o.threads});
    apply(o.solver, c);
    engine::SweepOptions so;
    so.threads = o.threads;
    so.keep_events = o.events;
    std::size_t shown = 0;
    so.progress = [&](std::size_t done, std::size_t total) {
      progress(o.out, "sweep: collisions", done, total, shown);
    };
    if (c.dem.on && !o.out.plot.empty() && c.sweep_angles.angles_deg.empty())  // docs/dialects.md "How to replay"
      throw std::invalid_argument("sweep with dem: --plot is not available (except for sweep.angles)");
    // Streamed into the output as computed; a file appears (rename) only after the plot.
    io::Output out = open_output(o.out);
    std::vector<double> e;  // e(v) for the plot
    std::vector<io::AnglePoint> angle_points;  // an angle sweep's plot
    const bool angles = !c.sweep_angles.angles_deg.empty();
    so.angles_deg = c.sweep_angles.angles_deg;
    engine::BlockSink keep;
    if (!o.out.plot.empty())
      keep = [&](std::size_t, auto block) {
        for (const auto& r : block) {
          if (angles)
            angle_points.push_back({r.restitution, r.restitution_tangential, r.rebound_angle_deg});
          else
            e.push_back(r.restitution);
        }
      };
    const engine::SweepSummary s =
        io::stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so, c.dem.on ? &c : nullptr}, io::sweep_head(c),
                         o.out.csv, out, keep);
    if (!o.out.plot.empty() && angles)
      io::plot_angle_sweep(c.sweep_angles.angles_deg, angle_points, c.description, o.out.plot);
    else if (!o.out.plot.empty()) io::plot_sweep(c.sweep_velocities, e, s.sticking_windows, c.description, o.out.plot);
    out.commit();
  });
}

}  // namespace luding::cli
