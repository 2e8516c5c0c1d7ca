// Oblique replay throughput (not a test): Yade and Woo two-sphere oblique collisions per CPU
// second at t_c/50 on kp, μ = 0.5, k_t = 2/7 k1, angles 5°…80° (docs/dialects.md "Oblique
// replays"). Note the machine load (uptime) beside the numbers.
//   build/tests/dem/oblique_bench [N]   N collisions per code (default 20000)
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include "scenes.hpp"
#include "engine/replay_oblique_leapfrog.hpp"
using namespace luding::dem;
int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 20000;
  for (Code c : {Code::yade, Code::woo}) {
    const Scene s = make_scene("b", c, 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 1.0, 0);
    LeapfrogSetup o;
    o.s = s.setup;
    o.s.dt = contact_period(o.s, o.s.law.kp) / 50;
    o.inertia1 = o.inertia2 = 0.4 * o.s.m1 * o.s.r1 * o.s.r1;
    o.tan_phi = 0.5;
    o.k_t = 2.0 / 7.0 * o.s.law.k1;
    o.visc_t = o.s.law.gamma_n;
    double sum = 0;
    long steps = 0;
    const std::clock_t t0 = std::clock();
    for (long i = 0; i < n; ++i) {
      o.angle_deg = 5.0 + 75.0 * double(i % 16) / 15.0;
      const luding::model::CollisionResult r = luding::engine::replay_oblique_leapfrog(o);
      sum += r.restitution;
      steps += r.solver.steps;
    }
    const double cpu = double(std::clock() - t0) / CLOCKS_PER_SEC;
    std::printf("%s: %.3g oblique collisions/s CPU, %.1f steps/collision (e_n sum %.17g)\n", code_name(c), n / cpu,
                double(steps) / n, sum);
  }
}
