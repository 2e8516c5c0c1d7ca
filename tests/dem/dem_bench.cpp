// Replay throughput benchmark (not a test): collisions/s per dialect at t_c/50 (docs/dialects.md).
// Run: build/tests/dem/dem_bench; note the machine load (uptime) beside the numbers.
#include <chrono>
#include <cstdio>
#include "scenes.hpp"
using namespace luding::dem;
int main() {
  for (std::size_t c = 0; c < code_names().size(); ++c) {
    Scene s = make_scene("b", static_cast<Code>(c), 1e4, 5, 0.5, 0.05, 0, 0.8, 1.0, 1.0, 0);
    s.setup.dt = M_PI * std::sqrt(effective_mass(s.setup) / s.setup.law.kp) / 50;
    const int n = 20000;
    auto t0 = std::chrono::steady_clock::now();
    double sum = 0;
    for (int i = 0; i < n; ++i) { s.setup.start_gap = 1e-9 * (i % 16); sum += replay(s.setup).restitution; }
    double dtw = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %.3g collisions/s (e sum %g)\n", code_name(static_cast<Code>(c)), n / dtw, sum);
  }
}
