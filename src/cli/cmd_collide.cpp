#include "cmd_collide.hpp"

#include "io/command_plots.hpp"
#include "io/command_results.hpp"
#include "io/dem.hpp"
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

int run_collide(const CollideOptions& o) {
  return guarded([&] {
    check_output_options(o.out);
    io::Case c = io::load_case(o.case_file, io::Needs{.mass = true, .impact = true});
    apply(o.solver, c);
    c.solver.record_trajectory = !o.out.plot.empty() || o.out.csv;
    model::CollisionResult r;
    const nlohmann::json j = io::collide_result(c, &r);  // with dem: the replay (docs/dialects.md)
    if (!o.out.plot.empty()) io::plot_collision(r, c.description, o.out.plot);
    emit(o.out, o.out.csv ? io::trajectory_csv(r) : dump(j));
  });
}

}  // namespace luding::cli
