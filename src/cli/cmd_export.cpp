#include "cmd_export.hpp"

#include "dem/exports.hpp"
#include "io/export.hpp"

namespace luding::cli {

CLI::App* setup_export(CLI::App& app, ExportOptions& o) {
  CLI::App* cmd = app.add_subcommand("export", "Ready-to-paste input for a DEM code from a CASE.json or a fit result");
  cmd->add_option("file", o.file, "CASE.json or a `fit` result")->required()->check(CLI::ExistingFile);
  cmd->add_option("--to", o.to, "Target code")->required()->check(CLI::IsMember(dem::export_targets()));
  add_output_options(*cmd, o.out, false);
  cmd->footer(
      "Codes: mercurydpm liggghts-luding liggghts-hysteresis liggghts-hysteresis-3.0.4 aspherix yade woo lammps "
      "(lammps: elastic limit kp = k1, kc = 0, f0 = 0 only).");
  return cmd;
}

int run_export(const ExportOptions& o) {
  return guarded([&] {
    const io::Case c = io::load_export_source(o.file);
    emit(o.out, io::export_case(c, o.to));
  });
}

}  // namespace luding::cli
