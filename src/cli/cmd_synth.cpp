#include "cmd_synth.hpp"

#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/synth.hpp"

namespace luding::cli {

CLI::App* setup_synth(CLI::App& app, SynthOptions& o) {
  CLI::App* cmd = app.add_subcommand("synth",
                                     "Synthetic TARGET.json for `fit` from known parameters "
                                     "(velocities, preloads, noise sigma, seed in SPEC.json)");
  cmd->add_option("spec", o.spec_file, "SPEC.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--noise", o.noise, "on|off: override synth.noise")->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--seed", o.seed, "Override synth.seed");
  add_output_options(*cmd, o.out, false, false);  // a TARGET.json: no CSV, nothing to plot
  return cmd;
}

int run_synth(const SynthOptions& o) {
  return guarded([&] {
    const nlohmann::json spec = io::read_json_file(o.spec_file);
    std::optional<bool> noise;
    if (o.noise) noise = *o.noise == "on";
    nlohmann::json target;
    try {
      target = io::synthesize(spec, noise, o.seed);
    } catch (const io::InputError& e) {
      throw io::InputError(e.path(), e.message() + " (in " + o.spec_file + ")");
    }
    emit(o.out, dump(target));
  });
}

}  // namespace luding::cli
