// Oblique replay throughput (not a test): collisions per CPU second of engine::replay_oblique_vv
// for each velocity-Verlet code, two 1 mm spheres (ρ = 2500), k1 = 1e4 N/m, kp/k1 = 5,
// kc/k1 = 0.5, φf = 0.05, e = 0.8, μ = 0.5, v_n = 1 m/s, angles 0.5°–85° in turn, dt = t_c/50
// on kp (docs/dialects.md "Oblique replays"). Note the machine load (uptime) beside the numbers.
//   build/tools/bench/bench_oblique_replay [N]   N collisions per code (default 20000)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "dem/damping.hpp"
#include "engine/replay_oblique.hpp"

using namespace luding;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 20000;
  for (const dem::Code code : {dem::Code::liggghts_luding, dem::Code::liggghts_hysteresis, dem::Code::aspherix,
                               dem::Code::mercurydpm}) {
    dem::ObliqueSetup o;
    const double r = 1e-3, m = 4.0 / 3.0 * M_PI * r * r * r * 2500.0;
    o.s.m1 = o.s.m2 = m, o.s.r1 = o.s.r2 = r, o.s.v0 = 1.0, o.s.x1 = -r;
    o.s.law.code = code;
    o.s.law.k1 = 1e4, o.s.law.kp = 5e4, o.s.law.kc = 5e3, o.s.law.phi_f = 0.05, o.s.law.a12 = r;
    o.s.law.gamma_n = dem::liggghts_gamma(0.8, 0.5 * m, o.s.law.k1);
    o.s.dt = dem::contact_period(o.s, o.s.law.kp) / 50;
    o.tan = dem::resolve_tangential(code, {}, 0.5, o.s.law.k1, o.s.law.gamma_n);
    double sum = 0.0;
    long steps = 0;
    const std::clock_t t0 = std::clock();
    for (int i = 0; i < n; ++i) {
      o.v_t = std::tan((0.5 + 84.5 * (i % 64) / 63.0) * M_PI / 180.0);
      o.s.start_gap = 1e-9 * (i % 16);
      const model::CollisionResult c = engine::replay_oblique_vv(o);
      sum += c.restitution;
      steps += c.solver.steps;
    }
    const double cpu = double(std::clock() - t0) / CLOCKS_PER_SEC;
    std::printf("%s: %.3g collisions/s CPU, %.1f steps/collision (e sum %.17g)\n", dem::code_name(code), n / cpu,
                double(steps) / n, sum);
  }
  return 0;
}
