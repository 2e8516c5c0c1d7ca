// `sweep CASE.json` (docs/cli.md): collisions over sweep.velocities (or sweep.angles), streamed
// into the output as they are computed, with the sticking windows.
#include <stdexcept>

#include "app/results.hpp"
#include "app/runs.hpp"
#include "io/command_plots.hpp"
#include "io/result_stream.hpp"

namespace luding::app {

namespace {
void plot(const io::Case& c, const engine::SweepSummary& s, const std::vector<double>& e,
          const std::vector<io::AnglePoint>& angle_points, const std::string& file) {
  if (!c.sweep_angles.angles_deg.empty())
    io::plot_angle_sweep(c.sweep_angles.angles_deg, angle_points, c.description, file);
  else
    io::plot_sweep(c.sweep_velocities, e, s.sticking_windows, c.description, file);
}
}  // namespace

Reply run_sweep(const Request& r) {
  const unsigned threads = unsigned(r.values.integer("threads").value_or(0));
  const io::Case c = read_case(r, io::Needs{.mass = true, .sweep = true, .threads = threads}, true);
  const bool angles = !c.sweep_angles.angles_deg.empty();
  if (c.dem.on && !r.plot.empty() && !angles)  // docs/dialects.md "How to replay"
    throw std::invalid_argument("sweep with dem: --plot is not available (except for sweep.angles)");
  engine::SweepOptions so;
  so.threads = threads;
  so.keep_events = r.values.flag("events");
  so.progress = r.hooks.progress;
  so.angles_deg = c.sweep_angles.angles_deg;
  std::vector<double> e;                     // e(v) for the plot
  std::vector<io::AnglePoint> angle_points;  // an angle sweep's plot
  engine::BlockSink keep;
  if (!r.plot.empty())
    keep = [&](std::size_t, auto block) {
      for (const auto& p : block) {
        if (angles)
          angle_points.push_back({p.restitution, p.restitution_tangential, p.rebound_angle_deg});
        else
          e.push_back(p.restitution);
      }
    };
  std::string text;
  io::Output memory = io::Output::in_memory(text);
  const engine::SweepSummary s =
      io::stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so, c.dem.on ? &c : nullptr}, sweep_head(c),
                       r.csv, r.stream ? *r.stream : memory, keep);
  if (!r.plot.empty()) plot(c, s, e, angle_points, r.plot);
  Reply out;
  if (!r.stream) {
    memory.commit();
    out.doc = nlohmann::json::parse(text);
  }
  return out;
}

}  // namespace luding::app
