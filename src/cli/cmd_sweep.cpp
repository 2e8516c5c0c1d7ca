#include "cmd_sweep.hpp"

#include "io/command_plots.hpp"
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

int run_sweep(const SweepOptions& o) {
  return guarded([&] {
    check_output_options(o.out);
    io::Case c = io::load_case(o.case_file, io::Needs{.mass = true, .sweep = true});
    apply(o.solver, c);
    engine::SweepOptions so;
    so.threads = o.threads;
    so.keep_events = o.events;
    so.progress = [&](std::size_t done, std::size_t total) { progress(o.out, "sweep: collisions", done, total); };
    engine::SweepResult r;
    const nlohmann::json j = io::sweep_result(c, so, &r);
    if (!o.out.plot.empty()) io::plot_sweep(r, c.description, o.out.plot);
    emit(o.out, o.out.csv ? io::sweep_csv(r) : dump(j));
  });
}

}  // namespace luding::cli
