#include "cmd_curve.hpp"

#include "io/command_plots.hpp"
#include "io/command_results.hpp"
#include "io/result_stream.hpp"

namespace luding::cli {

CLI::App* setup_curve(CLI::App& app, CurveOptions& o) {
  CLI::App* cmd = app.add_subcommand("curve", "Quasi-static force-overlap curve along the case's `path`");
  cmd->add_option("case", o.case_file, "CASE.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--points", o.points, "Dense points per vertex interval (0: vertices only)")
      ->check(CLI::Range(0, io::kMaxCurveDensity));
  add_output_options(*cmd, o.out);
  return cmd;
}

int run_curve(const CurveOptions& o) {
  return guarded([&] {
    const io::Case c = io::load_case(o.case_file, io::Needs{.path = true});
    io::Output out = open_output(o.out);
    const engine::Curve curve = io::checked_curve(c, o.points);
    if (!o.out.plot.empty()) io::plot_curve(curve, c.description, o.out.plot);
    io::stream_curve(curve, io::curve_head(c), o.out.csv, out, c.dem.on ? &c : nullptr);
    out.commit();
  });
}

}  // namespace luding::cli
