// `check [DIR]` (docs/cli.md): every reference file of DIR replayed and compared; exit 1 on a
// mismatch. The summary is one JSON line on stdout; each file's verdict is a note.
#include <algorithm>
#include <filesystem>

#include "app/reference.hpp"
#include "app/runs.hpp"
#include "io/error.hpp"
#include "io/text.hpp"

namespace luding::app {

namespace fs = std::filesystem;

namespace {
// The *.json files of the directory, sorted; a FIFO or device would block or never end: noted, not opened.
std::vector<fs::path> reference_files(const std::string& dir, const Hooks& h) {
  if (!fs::is_directory(dir)) throw io::InputError("", "check: no directory " + io::printable(dir));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    std::error_code ec;
    if (!e.is_regular_file(ec)) {
      if (h.note) h.note("ludingcal: note: skipped " + io::printable(e.path().filename().string()) + " (not a regular file)");
      continue;
    }
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

Reply run_check(const Request& r) {
  const bool regenerate = r.values.flag("regenerate"), verbose = r.values.flag("verbose");
  const std::vector<fs::path> files = reference_files(r.path, r.hooks);
  std::size_t failed = 0;
  for (const auto& f : files) {
    const auto mismatches = check_reference_file(f, regenerate);
    failed += !mismatches.empty();
    if (!r.hooks.note || (!verbose && mismatches.empty())) continue;
    r.hooks.note((mismatches.empty() ? "ok       " : "MISMATCH ") + f.filename().string());
    for (std::size_t i = 0; i < mismatches.size() && i < 10; ++i)
      r.hooks.note("    " + mismatches[i].path + ": expected " + mismatches[i].expected + ", got " + mismatches[i].actual);
  }
  Reply out;
  out.text = nlohmann::json{{"checked", files.size()}, {"failed", failed}, {"regenerated", regenerate}}.dump() + "\n";
  out.failed = failed || files.empty();
  if (files.empty()) out.failure = "failed: check: no reference files in " + io::printable(r.path);
  return out;
}

}  // namespace luding::app
