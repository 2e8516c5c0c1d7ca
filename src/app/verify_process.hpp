#pragma once
// Running the real DEM codes for `ludingcal verify` (docs/verify.md): the one place of the project
// that starts processes. Each job runs in its directory with stdout and stderr in a log file, in
// its own process group, killed (the whole group) when it exceeds its time limit.
#include <string>
#include <vector>

namespace luding::app {

struct Job {
  std::vector<std::string> argv;  // argv[0]: the executable (a path, or a name searched on PATH)
  std::string dir;                // working directory
  std::string log;                // stdout + stderr, a file name in dir
};

struct JobResult {
  int exit_code = -1;            // the process's exit status; -1 when killed or not started
  bool timed_out = false;
  double seconds = 0.0;          // wall time from start to end of this process
  double cpu_seconds = 0.0;      // its user + system time (and its children's)
  std::string error;             // why it could not be started, if so
};

// The absolute path of `name` (as given when it contains '/', else searched on PATH); "" when
// there is no executable file of that name.
std::string find_executable(const std::string& name);

// Runs all jobs, at most `parallel` at a time, each with `time_limit` seconds; results in the
// order of `jobs`. Never throws for a job that fails: its result says how.
std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, int parallel, double time_limit);

}  // namespace luding::app
