// Cost grid of docs/benchmarks.md: is the cost per collision flat in the impact velocity and in
// kp/k1? The adhesive case (kc/k1 = 0.5, undamped) over v0 = 1e-6 .. 1e2 m/s, kp/k1 = 1.001 .. 1e4,
// for exact, the default GSL configuration and Verlet at t_c/50. Slow impacts rebound, faster ones
// may stick (k2/k1 ≥ 2 + k1/kc = 4) or go beyond δ*: all regimes are in the grid.
#include <cstdio>

#include "results.hpp"

namespace luding::bench {

std::vector<GridPoint> run_grid(const Options& o) {
  const double ratios[] = {1.001, 1.01, 1.1, 2, 5, 10, 100, 1e3, 1e4};
  TimingOptions t = o.timing;
  t.min_batch_seconds = std::min(t.min_batch_seconds, 0.01);
  t.repeats = std::min(t.repeats, 3);
  std::vector<GridPoint> grid;
  for (double kp : ratios) {
    for (double v0 = 1e-6; v0 < 2e2; v0 *= 10) {
      const Case c = make_case("grid", "adhesive, kc/k1 = 0.5", false, kp, 0.5, 1.0, v0);
      const model::CollisionResult ref = engine::collide(c.law, c.scene, exact_config());
      const Run runs[] = {{"exact", 0.0, exact_config(), false},
                          {"rk8pd", 1e-10, gsl_config("rk8pd", 1e-10, 1e-14), false},
                          {"verlet", 50, verlet_config(50), false}};
      for (const Run& r : runs) {
        GridPoint g{v0, kp, r.method, r.param, ref.stuck, static_cast<long>(ref.events.size()), {}};
        g.point = measure(c, r, ref, t);
        std::fprintf(stderr, "  grid kp/k1 %-6g v0 %-6g %-7s %10.3e s  err %.2e %s\n", kp, v0, r.method.c_str(),
                     g.point.time.min, g.point.err.combined, g.point.failure.c_str());
        grid.push_back(g);
      }
    }
  }
  return grid;
}

}  // namespace luding::bench
