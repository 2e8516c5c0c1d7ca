#include "cmd_params.hpp"

#include "common.hpp"
#include "io/parameters.hpp"

namespace luding::cli {

CLI::App* setup_params(CLI::App& app) {
  return app.add_subcommand("params", "Print the contact parameter table (names, symbols, units, restrictions)");
}

int run_params() {  // through Output: a full or closed stdout is exit 1, never a silent 0
  return guarded([] { emit(OutputOptions{}, io::parameters_markdown()); });
}

}  // namespace luding::cli
