#pragma once
// `ludingcal verify RESULT.json --code CODE` (docs/verify.md): the export of a fit, pasted into a
// complete input script per pair and velocity, run in the real code; the real e of every start
// phase against the replay's. Nothing but the installed code and the export text is used.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace luding::app {

struct VerifyOptions {
  std::string code;        // liggghts-luding, liggghts-hysteresis or yade
  std::string executable;  // "" → liggghts / yade on PATH
  int phases = 8;          // start gaps k/phases · v0 dt per velocity
  std::optional<double> dt;
  int parallel = 2;           // real runs at a time
  double time_limit = 600.0;  // [s] per run
  std::string keep;           // keep the scripts and logs in this directory ("" → removed)
  double tolerance = 1e-8;    // relative, per run
};

// The codes verify can run.
const std::vector<std::string>& verify_codes();

// The whole result: {"ludingcal", "code", "executable", "dt", "phases", "tolerance", "points",
// "runs", "scripts", "directory", "timing", "passed"}. InputError for a bad source or option and
// for a code that is not installed (exit 2); std::runtime_error when a real run fails (exit 1).
nlohmann::json verify(const std::string& file, const VerifyOptions& o);

}  // namespace luding::app
