#pragma once
// Running one row of the command table from the command line: the input file read, the row's
// Request built with the command line's hooks (progress and notes on stderr unless -q), the
// reply written to -o or stdout (atomically; streamed commands as they compute).
#include <string>

#include "app/command.hpp"
#include "common.hpp"

namespace luding::cli {

// The exit code: 0, 1 (failed, or the run says so), 2 (usage or input error).
int run(const app::Command& row, const std::string& input, app::Values values, const OutputOptions& out);

// The hooks of a fit on the command line (fit_report.cpp): progress at most every 0.2 s on a
// terminal, the summary and the table of each fit.
std::function<std::function<void(const fit::Progress&)>(long)> fit_progress(const OutputOptions& out);
std::function<void(const fit::FitResult&, const std::string&)> fit_done(const OutputOptions& out);

}  // namespace luding::cli
