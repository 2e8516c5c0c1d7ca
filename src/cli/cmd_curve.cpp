#include "cmd_curve.hpp"

#include "io/command_plots.hpp"
#include "io/plot.hpp"
#include "io/results.hpp"

namespace luding::cli {

CLI::App* setup_curve(CLI::App& app, CurveOptions& o) {
  CLI::App* cmd = app.add_subcommand("curve", "Quasi-static force-overlap curve along the case's `path`");
  cmd->add_option("case", o.case_file, "CASE.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--points", o.points, "Dense points per vertex interval (0: vertices only)")
      ->check(CLI::Range(0, 100000));
  add_output_options(*cmd, o.out);
  return cmd;
}

int run_curve(const CurveOptions& o) {
  return guarded([&] {
    check_output_options(o.out);
    const io::Case c = io::load_case(o.case_file, io::Needs{.path = true});
    engine::Curve curve;
    const nlohmann::json j = io::curve_result(c, o.points, &curve);
    if (!o.out.plot.empty()) io::plot_curve(curve, c.description, o.out.plot);
    emit(o.out, o.out.csv ? io::curve_csv(curve) : dump(j));
  });
}

}  // namespace luding::cli
