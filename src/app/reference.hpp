#pragma once
// The reference regression (`ludingcal check`, docs/cli.md): a reference file names a command, a
// case, the result fields it pins, their tolerance and the expected values; replaying it runs
// the command's row of the table (app/command.hpp) on the case, with the file's options checked
// as that row's options, and compares the pinned fields.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/compare.hpp"

namespace luding::app {


// Runs one reference file; returns its mismatches. `regenerate` rewrites its expected values
// (and generated_by) atomically instead. InputError names the file's key on a malformed file.
std::vector<io::Mismatch> check_reference_file(const std::filesystem::path& file, bool regenerate);

}  // namespace luding::app
