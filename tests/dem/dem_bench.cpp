// Replay throughput benchmark (not a test): collisions/s per dialect at t_c/50 on kp, CPU time
// (docs/dialects.md "Replay throughput"). Note the machine load (uptime) beside the numbers.
//   build/tests/dem/dem_bench [N [CODE]]   N collisions per code (default 20000); CODE: one code only
// For instruction counts run one code under callgrind with N and N + 1000 and take the difference.
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include "scenes.hpp"
#include "engine/replay.hpp"
using namespace luding::dem;
int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 20000;
  const std::string only = argc > 2 ? argv[2] : "";
  for (std::size_t c = 0; c < code_names().size(); ++c) {
    if (!only.empty() && only != code_names()[c]) continue;
    Scene s = make_scene("b", static_cast<Code>(c), 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 1.0, 0);
    s.setup.dt = contact_period(s.setup, s.setup.law.kp) / 50;
    const std::clock_t t0 = std::clock();
    double sum = 0;
    long steps = 0;
    for (int i = 0; i < n; ++i) {
      s.setup.start_gap = 1e-9 * (i % 16);
      const ReplayResult r = luding::engine::replay_result(s.setup);
      sum += r.restitution;
      steps += r.steps;
    }
    const double cpu = double(std::clock() - t0) / CLOCKS_PER_SEC;
    std::printf("%s: %.3g collisions/s CPU, %.1f steps/collision (e sum %.17g)\n", code_name(static_cast<Code>(c)),
                n / cpu, double(steps) / n, sum);
  }
}
