#include "cmd_verify.hpp"

#include <iostream>

#include "io/plot.hpp"

namespace luding::cli {

CLI::App* setup_verify(CLI::App& app, VerifyCmdOptions& o) {
  CLI::App* cmd = app.add_subcommand("verify", "Run a fit's export in the real DEM code and compare with the replay");
  cmd->add_option("result", o.file, "A `fit` result (or a CASE.json with impact)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--code", o.verify.code, "Real code: liggghts-luding, liggghts-hysteresis or yade")->required();
  cmd->add_option("--executable", o.verify.executable, "The code's executable (default: liggghts / yade on PATH)");
  cmd->add_option("--phases", o.verify.phases, "Start gaps per velocity (k/N v0 dt)")->default_val(8);
  cmd->add_option("--dt", o.verify.dt, "Time step [s] (needed when the fit assumed the continuum law)");
  cmd->add_option("--jobs", o.verify.parallel, "Real runs at a time")->default_val(2);
  cmd->add_option("--time-limit", o.verify.time_limit, "Seconds per real run")->default_val(600);
  cmd->add_option("--keep", o.verify.keep, "Keep the scripts and logs in this directory");
  add_output_options(*cmd, o.out, false);
  cmd->footer("Exit 1 when a real run's e differs from the replay's by more than 1e-8 (relative). "
              "Exit 2 when the code is not installed.");
  return cmd;
}

int run_verify(const VerifyCmdOptions& o) {
  bool passed = true;
  const int rc = guarded([&] {
    check_output_options(o.out);
    const nlohmann::json r = io::verify(o.file, o.verify);
    passed = r.at("passed").get<bool>();
    if (!o.out.quiet) std::cerr << io::verify_table(r);
    if (!o.out.plot.empty()) {
      if (io::gnuplot_available())
        io::plot_verify(r, o.out.plot);
      else
        std::cerr << "ludingcal: --plot skipped: gnuplot not found (apt-get install gnuplot-nox)\n";
    }
    emit(o.out, dump(r));
  });
  if (rc == 0 && !passed) {
    std::cerr << "ludingcal: verify: the real code differs from the replay by more than 1e-8 on some run\n";
    return 1;
  }
  return rc;
}

}  // namespace luding::cli
