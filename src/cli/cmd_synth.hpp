#pragma once
// `ludingcal synth SPEC.json`: synthetic TARGET.json from known parameters (docs/fit.md
// "Worked examples"): the case's contact gives the truth; velocities, preloads, noise sigma and
// seed give the data. Deterministic: the same SPEC gives the same file.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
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

// SPEC (parsed JSON) → TARGET.json; throws io::InputError naming the SPEC path.
nlohmann::json synthesize(const nlohmann::json& spec, const std::optional<bool>& noise = std::nullopt,
                          const std::optional<unsigned long long>& seed = std::nullopt);

}  // namespace luding::cli
