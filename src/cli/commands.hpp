#pragma once
// The subcommands: one CLI11 subcommand per row of the command table (app/command.hpp), its
// options and their ranges taken from the row; running one builds the row's Request.
#include <CLI/CLI.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "common.hpp"

namespace luding::cli {

// What CLI11 parses an option of the table into (one of the members, by its kind).
struct Slot {
  std::optional<long long> integer;
  std::optional<double> real;
  std::optional<std::string> text;
  bool flag = false;
};

struct Subcommand {
  const app::Command* row = nullptr;
  CLI::App* app = nullptr;
  std::string input;  // the positional: the file or directory
  std::map<std::string, Slot> slots;  // by option key
  OutputOptions out;
};

struct Commands {
  std::vector<std::unique_ptr<Subcommand>> all;
};

void setup_all(CLI::App& app, Commands& c);
// argv[1] that is neither an option nor a command: the message names the commands and the closest
// one ("did you mean"); empty when argv[1] is fine (CLI11 then parses as usual).
std::string unknown_command(const CLI::App& app, int argc, const char* const* argv);
int run_selected(const Commands& c);

}  // namespace luding::cli
