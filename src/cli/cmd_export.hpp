#pragma once
// `ludingcal export FILE --to CODE`: ready-to-paste input for a DEM code (docs/dialects.md
// "Exports") from a CASE.json or a fit result.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common.hpp"

namespace luding::cli {

struct ExportOptions {
  std::string file;
  std::string to;
  std::optional<double> dt;  // --dt [s]: export (and replay) at this step
  OutputOptions out;
};

CLI::App* setup_export(CLI::App& app, ExportOptions& o);
int run_export(const ExportOptions& o);

}  // namespace luding::cli
