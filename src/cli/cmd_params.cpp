#include "cmd_params.hpp"

#include <iostream>

#include "io/parameters.hpp"

namespace luding::cli {

CLI::App* setup_params(CLI::App& app) {
  return app.add_subcommand("params", "Print the contact parameter table (names, symbols, units, restrictions)");
}

int run_params() {
  std::cout << io::parameters_markdown();
  return 0;
}

}  // namespace luding::cli
