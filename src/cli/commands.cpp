#include "commands.hpp"

#include "cmd_params.hpp"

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
  return 2;
}

}  // namespace luding::cli
