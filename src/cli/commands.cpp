#include "commands.hpp"

#include <algorithm>

#include "cmd_params.hpp"
#include "io/json_read.hpp"

namespace luding::cli {

void setup_all(CLI::App& app, Commands& c) {
  c.curve_cmd = setup_curve(app, c.curve);
  c.collide_cmd = setup_collide(app, c.collide);
  c.sweep_cmd = setup_sweep(app, c.sweep);
  c.fit_cmd = setup_fit(app, c.fit);
  c.synth_cmd = setup_synth(app, c.synth);
  c.check_cmd = setup_check(app, c.check);
  c.params_cmd = setup_params(app);
  c.export_cmd = setup_export(app, c.export_);
  c.verify_cmd = setup_verify(app, c.verify);
}

std::string unknown_command(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::vector<std::string> names;
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  const std::string word = argv[1];
  if (std::find(names.begin(), names.end(), word) != names.end()) return "";
  const std::string hint = io::closest(word, names);
  return "unknown command \"" + word + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
         "; the commands are " + list;
}

int run_selected(const Commands& c) {
  if (c.curve_cmd->parsed()) return run_curve(c.curve);
  if (c.collide_cmd->parsed()) return run_collide(c.collide);
  if (c.sweep_cmd->parsed()) return run_sweep(c.sweep);
  if (c.fit_cmd->parsed()) return run_fit(c.fit);
  if (c.synth_cmd->parsed()) return run_synth(c.synth);
  if (c.check_cmd->parsed()) return run_check(c.check);
  if (c.params_cmd->parsed()) return run_params();
  if (c.export_cmd->parsed()) return run_export(c.export_);
  if (c.verify_cmd->parsed()) return run_verify(c.verify);
  return 2;
}

}  // namespace luding::cli
