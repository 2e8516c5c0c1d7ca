#pragma once
// The complete input scripts of `ludingcal verify` (docs/verify.md) and the reading of their
// output. One script per pair and velocity holds every start phase: the pairs sit side by side,
// far enough apart never to touch each other, around the export text exactly as printed.
#include <string>
#include <vector>

#include "dem/replay.hpp"

namespace luding::io {

enum class RealCode { liggghts, yade };

// One collision of a script: the replay's setup (its start gap is the phase's).
struct Phase {
  dem::ReplaySetup setup;
  double density1 = 0.0, density2 = 0.0;  // [kg/m³] (density2 unused for a wall)
  int type1 = 1, type2 = 1;               // LIGGGHTS atom types (a wall's type is in the export's wall line)
};

struct Script {
  std::string text;
  std::string output;  // the file (LIGGGHTS dump) or "" (Yade prints to its log)
};

// The script that runs `phases` (same v0, dt, bodies; start gaps differ) for `steps` steps around
// `export_text`; `tag` names its output files; `types`: LIGGGHTS' create_box count. A wall is the
// export's plane z = 0; sphere pairs move along x at a height that never reaches it.
Script real_script(RealCode code, const std::string& export_text, const std::vector<Phase>& phases, long steps,
                   const std::string& tag, int types = 1);

// The command line that runs `file` with `executable`.
std::vector<std::string> real_command(RealCode code, const std::string& executable, const std::string& file);

// e of each phase from the run's output (`text`: the dump for LIGGGHTS, the log for Yade): the
// separation speed over v0, 0 for a pair still in contact at the end (stuck, as the replay).
// Throws std::runtime_error when a phase is missing from the output.
std::vector<double> real_restitution(RealCode code, const std::string& text, const std::vector<Phase>& phases);

}  // namespace luding::io
