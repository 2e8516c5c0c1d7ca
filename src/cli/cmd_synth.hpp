#pragma once
// `ludingcal synth SPEC.json`: synthetic TARGET.json from known parameters (io/synth.hpp).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "common.hpp"

namespace luding::cli {

struct SynthOptions {
  std::string spec_file;
  std::optional<std::string> noise;  // "on" / "off": overrides synth.noise
  std::optional<unsigned long long> seed;
  OutputOptions out;
};

CLI::App* setup_synth(CLI::App& app, SynthOptions& o);
int run_synth(const SynthOptions& o);

}  // namespace luding::cli
