// ludingcal: verify and calibrate the Luding adhesive elasto-plastic contact law.
// Each subcommand lives in its own cmd_*.cpp; this file only registers and dispatches.
#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>
#include <new>
#include <string>

#include "cli/commands.hpp"
#include "io/cleanup.hpp"
#include "io/text.hpp"

namespace {
// Out of memory is exit 1 with a message, never a signal (issue 21). The first failed allocation
// frees a reserve and throws std::bad_alloc, which cli::guarded reports; the reserve leaves room
// for what the unwinding itself allocates (nlohmann's destructor of a large document does). A
// failure after that (the reserve was not enough) ends the run at once: temporaries removed,
// message, exit 1.
std::atomic<char*> reserve{nullptr};
void out_of_memory() {
  if (char* r = reserve.exchange(nullptr)) {
    delete[] r;
    throw std::bad_alloc();
  }
  luding::io::emergency_exit("ludingcal: failed: out of memory\n", 1);
}

// A usage error: CLI11's message echoes argv, so its bytes are escaped (0xFF, newlines, terminal
// escapes) like every other echo of the user's text.
int usage_error(const std::string& message) {
  std::cerr << "ludingcal: error: " << luding::io::printable(message) << "\nRun with --help for more information.\n";
  return 2;  // usage errors exit 2 (docs/cli.md)
}

int main_body(int argc, char** argv) {
  CLI::App app{"ludingcal " LUDINGCAL_VERSION
               " - reference tool for the Luding (2008) adhesive, elasto-plastic, hysteretic normal contact "
               "model: exact force-overlap curves, collisions, sweeps and calibration.",
               "ludingcal"};
  app.set_version_flag("--version", "ludingcal " LUDINGCAL_VERSION);
  app.require_subcommand(1);
  luding::cli::Commands commands;
  luding::cli::setup_all(app, commands);
  if (const std::string bad = luding::cli::unknown_command(app, argc, argv); !bad.empty()) return usage_error(bad);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usage_error(e.what());
  }
  return luding::cli::run_selected(commands);
}
}  // namespace

int main(int argc, char** argv) {
  luding::io::install_output_guards();  // signals, SIGPIPE, closed standard descriptors
  reserve = new char[32u << 20];        // 32 MiB of address space, never touched
  std::set_new_handler(out_of_memory);
  try {
    return main_body(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "ludingcal: failed: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "ludingcal: failed: " << luding::io::printable_message(e.what()) << "\n";
  }
  return 1;
}
