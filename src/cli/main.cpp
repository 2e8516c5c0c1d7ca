// ludingcal: verify and calibrate the Luding adhesive elasto-plastic contact law.
// Each subcommand lives in its own cmd_*.cpp; this file only registers and dispatches.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/commands.hpp"
#include "io/cleanup.hpp"

int main(int argc, char** argv) {
  luding::io::install_output_guards();  // signals, SIGPIPE, closed standard descriptors
  CLI::App app{"ludingcal " LUDINGCAL_VERSION
               " - reference tool for the Luding (2008) adhesive, elasto-plastic, hysteretic normal contact "
               "model: exact force-overlap curves, collisions, sweeps and calibration.",
               "ludingcal"};
  app.set_version_flag("--version", "ludingcal " LUDINGCAL_VERSION);
  app.require_subcommand(1);
  luding::cli::Commands commands;
  luding::cli::setup_all(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage errors exit 2 (interface.md)
  }
  return luding::cli::run_selected(commands);
}
