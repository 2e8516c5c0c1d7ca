// The only file that starts processes (docs/architecture.md): fork + execvp, a process group per
// job so that a timed-out code is killed with whatever it started, wait4 for the CPU time.
#include "app/verify_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <thread>

namespace luding::app {


namespace {
using Clock = std::chrono::steady_clock;

bool executable_file(const std::string& p) {
  struct stat st{};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

// In the child: directory, log, own group, exec. Only async-signal-safe calls after fork.
[[noreturn]] void exec_child(const Job& j, const std::vector<char*>& argv, const std::string& exe) {
  ::setpgid(0, 0);
  if (::chdir(j.dir.c_str()) != 0) ::_exit(126);
  const int fd = ::open(j.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) ::_exit(126);
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) ::dup2(null, 0);
  ::execv(exe.c_str(), argv.data());
  ::_exit(127);
}

struct Running {
  std::size_t index;
  Clock::time_point start;
  bool killed = false;
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

std::string find_executable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return executable_file(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':'))
    if (!d.empty() && executable_file(d + "/" + name)) return d + "/" + name;
  return "";
}

namespace {
// Starts job `index`; its pid, or 0 with the reason in `error`.
pid_t start_job(const Job& j, std::string& error) {
  const std::string exe = find_executable(j.argv.empty() ? "" : j.argv[0]);
  if (exe.empty()) {
    error = "no executable \"" + (j.argv.empty() ? std::string() : j.argv[0]) + "\"";
    return 0;
  }
  std::vector<char*> argv;
  for (const std::string& a : j.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(j, argv, exe);
  if (pid < 0) {
    error = std::string("fork failed: ") + std::strerror(errno);
    return 0;
  }
  ::setpgid(pid, pid);  // also here: no race with a kill before the child's own setpgid
  return pid;
}
}  // namespace

std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, int parallel, double time_limit) {
  std::vector<JobResult> out(jobs.size());
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  if (parallel < 1) parallel = 1;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && int(running.size()) < parallel) {
      const Clock::time_point start = Clock::now();
      const pid_t pid = start_job(jobs[next], out[next].error);
      if (pid > 0) running[pid] = Running{next, start};
      ++next;
    }
    int status = 0;
    struct rusage ru{};
    const pid_t done = ::wait4(-1, &status, WNOHANG, &ru);
    if (done > 0 && running.count(done)) {
      const Running r = running[done];
      running.erase(done);
      JobResult& res = out[r.index];
      res.seconds = seconds_since(r.start);
      res.cpu_seconds = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
      res.timed_out = r.killed;
      res.exit_code = WIFEXITED(status) && !r.killed ? WEXITSTATUS(status) : -1;
      continue;
    }
    for (auto& [pid, r] : running)
      if (!r.killed && seconds_since(r.start) > time_limit) {
        ::kill(-pid, SIGKILL);  // the job's whole process group
        r.killed = true;
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return out;
}

}  // namespace luding::app
