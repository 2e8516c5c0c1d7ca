#pragma once
// `ludingcal export FILE --to CODE`: ready-to-paste input for a DEM code (docs/dialects.md
// "Exports") from a CASE.json or a fit result.
#include <CLI/CLI.hpp>
#include <string>

#include "common.hpp"

namespace luding::cli {

struct ExportOptions {
  std::string file;
  std::string to;
  OutputOptions out;
};

CLI::App* setup_export(CLI::App& app, ExportOptions& o);
int run_export(const ExportOptions& o);

// The export text of a case (also used by `fit --export CODE`); throws InputError /
// std::invalid_argument with the reason when the code cannot express the parameters.
std::string export_case(const io::Case& c, const std::string& target);

}  // namespace luding::cli
