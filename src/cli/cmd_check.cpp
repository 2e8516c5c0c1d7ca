#include "cmd_check.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "common.hpp"
#include "io/error.hpp"
#include "io/reference.hpp"
#include "io/text.hpp"

namespace luding::cli {

namespace fs = std::filesystem;
using nlohmann::json;

CLI::App* setup_check(CLI::App& app, CheckOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("check", "Compare every reference file in DIR with a fresh run; exit 1 on a mismatch");
  cmd->add_option("dir", o.dir, "Directory of reference files (default: reference)");
  cmd->add_flag("--regenerate", o.regenerate, "Recompute and rewrite the expected values of every file");
  cmd->add_flag("-v,--verbose", o.verbose, "List every file checked");
  return cmd;
}

int run_check(const CheckOptions& o) {
  int rc = 0;
  const int guard = guarded([&] {
    if (!fs::is_directory(o.dir)) throw io::InputError("", "check: no directory " + io::printable(o.dir));
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(o.dir)) {
      if (e.path().extension() != ".json") continue;
      std::error_code ec;  // a FIFO or device would block or never end: listed, not opened
      if (!e.is_regular_file(ec)) {
        std::cerr << "ludingcal: note: skipped " << io::printable(e.path().filename().string())
                  << " (not a regular file)\n";
        continue;
      }
      files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    std::size_t failed = 0;
    for (const auto& f : files) {
      const auto mismatches = io::check_reference_file(f, o.regenerate);
      failed += !mismatches.empty();
      if (o.verbose || !mismatches.empty())
        std::cerr << (mismatches.empty() ? "ok       " : "MISMATCH ") << f.filename().string() << "\n";
      for (std::size_t i = 0; i < mismatches.size() && i < 10; ++i)
        std::cerr << "    " << mismatches[i].path << ": expected " << mismatches[i].expected << ", got "
                  << mismatches[i].actual << "\n";
    }
    std::cout << json{{"checked", files.size()}, {"failed", failed}, {"regenerated", o.regenerate}}.dump() << "\n";
    if (files.empty()) throw std::runtime_error("check: no reference files in " + io::printable(o.dir));
    rc = failed ? 1 : 0;
  });
  return guard ? guard : rc;
}

}  // namespace luding::cli
