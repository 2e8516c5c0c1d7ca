#pragma once
// Helpers for the tests that run the real LIGGGHTS and Yade binaries (Debian packages
// `liggghts`, `yade`): a scratch directory, running a command, reading numbers back.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/verify_process.hpp"

namespace real_runs {

// The process runner of `ludingcal verify` (app/verify_process.hpp): one way of starting the codes.
inline bool on_path(const std::string& exe) { return !luding::app::find_executable(exe).empty(); }

// Skips the running test case (with a message) when the binary `exe` is not on PATH.
#define REAL_RUNS_NEED_BINARY(exe)                                    \
  do {                                                                \
    if (!real_runs::on_path(exe)) {                                   \
      WARN("skipped: " exe " not on PATH (apt-get install " exe ")"); \
      return;                                                         \
    }                                                                 \
  } while (false)

// A number as the input scripts take it: every digit of the double (%.17g).
inline std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// A fresh directory under the build tree's temp dir, removed at scope exit.
struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& tag) {
    char tmpl[] = "/tmp/ludingcal-real-XXXXXX";
    dir = mkdtemp(tmpl) ? std::filesystem::path(tmpl) / tag : std::filesystem::path();
    std::filesystem::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir.parent_path(), ec);
  }
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

inline void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// Runs `cmd` (through sh) in `dir`, at most 10 minutes; returns its exit status (output goes to
// dir/run.log; -1 when it was killed at the limit or could not start).
inline int run(const Scratch& s, const std::string& cmd) {
  return luding::app::run_jobs({luding::app::Job{{"sh", "-c", cmd}, s.dir.string(), "run.log"}}, 1, 600.0)[0].exit_code;
}

// Writes `script` to dir/`name` and runs `cmd` on it in dir; returns its exit status.
inline int run_script(const Scratch& s, const std::string& name, const std::string& script, const std::string& cmd) {
  write(s.file(name), script);
  return run(s, cmd);
}

// All numbers of lines starting with `tag` (e.g. "V "), in order.
inline std::vector<std::vector<double>> tagged(const std::string& text, const std::string& tag) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(tag, 0) != 0) continue;
    std::istringstream l(line.substr(tag.size()));
    std::vector<double> row;
    double x;
    while (l >> x) row.push_back(x);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace real_runs
