#pragma once
// The reference regression (`ludingcal check`, docs/cli.md): a reference file names a command, a
// case, the result fields it pins, their tolerance and the expected values; replaying it runs
// the command's own io/ result builder on the case and compares the pinned fields.
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "io/compare.hpp"

namespace luding::io {

// Commands a reference file may replay: (case, options) → the command's JSON result.
using Replay = std::function<nlohmann::json(Case&, const nlohmann::json& options)>;
struct ReplayEntry {
  Needs needs;
  Replay run;
};
const std::map<std::string, ReplayEntry>& replays();

// Runs one reference file; returns its mismatches. `regenerate` rewrites its expected values
// (and generated_by) atomically instead. InputError names the file's key on a malformed file.
std::vector<Mismatch> check_reference_file(const std::filesystem::path& file, bool regenerate);

}  // namespace luding::io
