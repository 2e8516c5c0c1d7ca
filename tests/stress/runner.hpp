#pragma once
// Runs one collision in a forked child with a CPU-time limit, so that a run that never ends
// (a finding in itself: "every run finishes in well under a second") costs the suite at most
// the limit instead of hanging it. POSIX only (the suite runs on Debian).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "stress.hpp"

namespace stress {

// Sanitizer builds (tools/hardening.sh) run several times slower: same limit in "Release seconds".
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSlowdown = 10;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kSlowdown = 10;
#else
constexpr int kSlowdown = 1;
#endif
#else
constexpr int kSlowdown = 1;
#endif

namespace detail {
struct Wire {  // the scalars of a Run, sent through a pipe
  bool ok;
  double cpu, restitution, contact_time, max_overlap, max_force, residual, exit_velocity;
  bool stuck, orbit;
  double orbit_low, orbit_high, rest;
  double impact, rebound, plastic, viscous, friction, left;
  long events;
  char error[512];
};

inline Wire to_wire(const Run& r) {
  Wire w{};
  const model::CollisionResult& x = r.r;
  w = {r.ok,
       r.cpu_seconds,
       x.restitution,
       x.contact_time,
       x.max_overlap,
       x.max_force,
       x.residual_overlap,
       x.exit_velocity,
       x.stuck,
       x.orbit,
       x.orbit_low,
       x.orbit_high,
       x.rest_overlap,
       x.energy.impact,
       x.energy.rebound,
       x.energy.plastic,
       x.energy.viscous,
       x.energy.friction,
       x.energy.left,
       r.events,
       {}};
  std::strncpy(w.error, r.error.c_str(), sizeof w.error - 1);
  return w;
}

inline Run from_wire(const Wire& w) {
  Run r;
  r.ok = w.ok;
  r.cpu_seconds = w.cpu;
  r.error = w.error;
  r.events = w.events;
  model::CollisionResult& x = r.r;
  x.restitution = w.restitution;
  x.contact_time = w.contact_time;
  x.max_overlap = w.max_overlap;
  x.max_force = w.max_force;
  x.residual_overlap = w.residual;
  x.exit_velocity = w.exit_velocity;
  x.stuck = w.stuck;
  x.orbit = w.orbit;
  x.orbit_low = w.orbit_low;
  x.orbit_high = w.orbit_high;
  x.rest_overlap = w.rest;
  x.energy = {w.impact, w.rebound, w.plastic, w.viscous, w.friction, w.left};
  return r;
}
}  // namespace detail

// `run` in a child limited to cpu_limit seconds of CPU (× kSlowdown under sanitizers).
inline Run run_limited(const model::LawParams& p, const model::Scene& s, const std::string& method, int cpu_limit = 1) {
  int fd[2];
  if (pipe(fd) != 0) return run(p, s, method);
  const pid_t pid = fork();
  if (pid < 0) return run(p, s, method);
  if (pid == 0) {
    close(fd[0]);
    const rlim_t limit = rlim_t(cpu_limit) * kSlowdown;
    const rlimit lim{limit, limit + 1};  // SIGXCPU at the soft limit
    setrlimit(RLIMIT_CPU, &lim);
    const detail::Wire w = detail::to_wire(run(p, s, method));
    const ssize_t n = write(fd[1], &w, sizeof w);
    _exit(n == ssize_t(sizeof w) ? 0 : 3);
  }
  close(fd[1]);
  detail::Wire w{};
  std::size_t got = 0;
  while (got < sizeof w) {
    const ssize_t n = read(fd[0], reinterpret_cast<char*>(&w) + got, sizeof w - got);
    if (n <= 0) break;
    got += std::size_t(n);
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got == sizeof w && WIFEXITED(status) && WEXITSTATUS(status) == 0) return detail::from_wire(w);
  Run r;
  r.killed = true;
  r.cpu_seconds = double(cpu_limit) * kSlowdown;
  r.error = "did not finish within " + std::to_string(cpu_limit * kSlowdown) + " s of CPU";
  return r;
}

}  // namespace stress
