#pragma once
// What every subcommand shares: output options, solver overrides, the error → exit-code map.
#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "io/case.hpp"
#include "io/output.hpp"

namespace luding::cli {

struct OutputOptions {
  std::string output;  // -o FILE (atomic); stdout when empty
  std::string plot;    // --plot FILE.svg|png
  bool csv = false;    // --csv: CSV instead of JSON
  bool quiet = false;  // no progress on stderr
};
void add_output_options(CLI::App& app, OutputOptions& o, bool with_csv = true, bool with_plot = true);
// Usage errors of the output options, before anything is computed (exit 2): the plot format.
void check_output_options(const OutputOptions& o);

struct SolverOverrides {
  std::optional<std::string> method;
  std::optional<double> rel_tol, abs_tol;
};
void add_solver_options(CLI::App& app, SolverOverrides& o);
void apply(const SolverOverrides& o, io::Case& c);

// -o FILE (atomic, io/output.hpp) or stdout; commit() it after the result is complete.
io::Output open_output(const OutputOptions& o);
// Writes text to -o (atomically) or stdout.
void emit(const OutputOptions& o, const std::string& text);
std::string dump(const nlohmann::json& j);

// Runs a command body: InputError / std::invalid_argument → 2, other exceptions → 1.
int guarded(const std::function<void()>& body);

// Progress line on stderr, unless quiet: overwritten in place with \r on a terminal, else one
// line per 10 % (logs); `shown` keeps the tenths already logged (calls may jump several).
void progress(const OutputOptions& o, const std::string& what, std::size_t done, std::size_t total, std::size_t& shown);
bool stderr_is_terminal();

}  // namespace luding::cli
