#pragma once
// SPEC.json → synthetic TARGET.json (docs/fit.md "Worked examples"): the case's contact gives the
// truth; velocities, preloads, noise sigma and seed give the data. Deterministic: the same SPEC
// gives the same file.
#include <nlohmann/json.hpp>
#include <optional>

namespace luding::app {

// Throws InputError naming the SPEC path; noise / seed override synth.noise / synth.seed.
nlohmann::json synthesize(const nlohmann::json& spec, const std::optional<bool>& noise = std::nullopt,
                          const std::optional<unsigned long long>& seed = std::nullopt);

}  // namespace luding::app
