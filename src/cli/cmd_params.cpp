#include "cmd_params.hpp"

#include <iostream>

#include "io/parameters.hpp"

namespace luding::cli {

CLI::App* setup_params(CLI::App& app) {
  return app.add_subcommand("params", "Print the contact parameter table (names, symbols, units, restrictions)");
}

int run_params() {
  std::cout << "| contact key | symbol | unit | restriction | meaning |\n|---|---|---|---|---|\n";
  for (const auto& p : io::contact_parameters())
    std::cout << "| " << p.name << " | " << (*p.symbol ? p.symbol : "") << " | " << p.unit << " | "
              << p.bound.describe() << " | " << p.doc << " |\n";
  return 0;
}

}  // namespace luding::cli
