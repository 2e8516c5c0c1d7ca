#include "cmd_export.hpp"

#include <iostream>

#include "dem/exports.hpp"
#include "io/error.hpp"
#include "io/export.hpp"
#include "io/pairs.hpp"

namespace luding::cli {

CLI::App* setup_export(CLI::App& app, ExportOptions& o) {
  CLI::App* cmd = app.add_subcommand("export", "Ready-to-paste input for a DEM code from a CASE.json or a fit result");
  cmd->add_option("file", o.file, "CASE.json or a `fit` result")->required()->check(CLI::ExistingFile);
  cmd->add_option("--to", o.to, "Target code")->required()->check(CLI::IsMember(dem::export_targets()));
  cmd->add_option("--dt", o.dt,
                  "Time step [s]; needed when it is not the fit's (the shift in e is then replayed and stated)");
  add_output_options(*cmd, o.out, false);
  std::string codes = "Codes:";
  for (const std::string& t : dem::export_targets()) codes += " " + t;  // the rows of dem::kCodes, then lammps
  cmd->footer(codes + " (lammps: elastic limit kp = k1, kc = 0, f0 = 0 only).");
  return cmd;
}

int run_export(const ExportOptions& o) {
  return guarded([&] {
    nlohmann::json doc;
    try {  // the messages of read_export_source: " (in FILE)" after the reason
      doc = io::read_json_file(o.file);
    } catch (const io::InputError& e) {
      throw io::InputError(e.path(), e.message() + " (in " + o.file + ")");
    }
    if (io::is_pairs_result(doc)) {  // several pairs: N × N matrices (docs/dialects.md "Several materials")
      std::vector<std::string> shift;
      const std::string text = io::export_pairs(doc, o.to, o.dt, &shift);
      if (!o.out.quiet)
        for (const std::string& line : shift) std::cerr << "export: " << line << "\n";
      emit(o.out, text);
      return;
    }
    const io::ExportSource s = io::read_export_source(o.file);
    std::vector<std::string> shift;
    const std::string text = io::export_at(s, o.to, o.dt, &shift);
    if (!o.out.quiet)
      for (const std::string& line : shift) std::cerr << "export: " << line << "\n";
    emit(o.out, text);
  });
}

}  // namespace luding::cli
