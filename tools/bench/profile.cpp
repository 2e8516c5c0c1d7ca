// Per-case cost of one method, for profiling (docs/benchmarks.md "Why the misses"):
//   bench_profile cases [exact|verlet] [--calls N] [--case NAME]
//                                                    CPU time per collision per case (min of
//                                                    batches, timing.hpp), or with --calls exactly
//                                                    N collisions per case and no timing (for
//                                                    valgrind --tool=callgrind: divide Ir by N)
//   bench_profile sweep THREADS [N] [ROUNDS]         engine::sweep of the kc0 case over N velocities
//                                                    (exact), process CPU time and wall time per
//                                                    collision: equal CPU per collision on 1 and 2
//                                                    threads means the sweep adds no contention.
#include <time.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cases.hpp"
#include "engine/sweep.hpp"
#include "measure.hpp"
#include "reference.hpp"
#include "timing.hpp"

namespace lb = luding::bench;
namespace engine = luding::engine;

namespace {

engine::SolverConfig config_of(const std::string& method) {
  return method == "verlet" ? lb::verlet_config(50) : lb::exact_config();
}

int run_cases(const std::string& method, long calls, const std::string& only) {
  const engine::SolverConfig cfg = config_of(method);
  lb::TimingOptions t;
  for (const lb::Case& c : lb::standard_cases()) {
    if (!c.head_on || (!only.empty() && c.name != only)) continue;
    if (calls > 0) {
      luding::model::CollisionResult r;
      for (long i = 0; i < calls; ++i) r = engine::collide(c.law, c.scene, cfg);
      const auto closed = lb::closed_form(c);  // the long-double closed forms of reference.cpp
      const double err = closed ? lb::compare(r, *closed).combined : NAN;
      std::printf(
          "%-18s %s %ld calls: e %.17g t_c %.17g max_overlap %.17g max_force %.17g rest %.17g "
          "viscous %.17g closed_err %.3g events %zu evals %ld\n",
          c.name.c_str(), method.c_str(), calls, r.restitution, r.contact_time, r.max_overlap, r.max_force,
          r.rest_overlap, r.energy.viscous, err, r.events.size(), r.solver.rhs_evaluations);
      continue;
    }
    const lb::Timing tm = lb::time_calls([&] { return engine::collide(c.law, c.scene, cfg).max_overlap; }, t);
    std::printf("%-18s %s cpu %.3f us  wall min %.3f us  median %.3f us\n", c.name.c_str(), method.c_str(),
                1e6 * tm.cpu_min, 1e6 * tm.min, 1e6 * tm.median);
  }
  return 0;
}

int run_sweep(unsigned threads, int n, int rounds) {
  const lb::Case c = lb::standard_cases()[5];  // kc0: no sticking windows, no bisection
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(0.01 * std::pow(100.0, i / (n - 1.0)));
  engine::SweepOptions o;
  o.threads = threads;
  double best_cpu = INFINITY, best_wall = INFINITY;
  for (int r = 0; r < rounds; ++r) {
    const double c0 = lb::process_cpu_seconds(), w0 = lb::now_seconds();
    const long count = engine::sweep(c.law, c.scene, v, lb::exact_config(), o).collisions;
    const double cpu = (lb::process_cpu_seconds() - c0) / count, wall = (lb::now_seconds() - w0) / count;
    best_cpu = std::fmin(best_cpu, cpu);
    best_wall = std::fmin(best_wall, wall);
  }
  std::printf("sweep threads %u n %d rounds %d: process cpu/collision min %.3f us, wall/collision min %.3f us\n",
              threads, n, rounds, 1e6 * best_cpu, 1e6 * best_wall);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "cases";
    if (mode == "sweep") {
      const unsigned threads = argc > 2 ? unsigned(std::atoi(argv[2])) : 1u;
      return run_sweep(threads, argc > 3 ? std::atoi(argv[3]) : 200000, argc > 4 ? std::atoi(argv[4]) : 5);
    }
    const std::string method = argc > 2 ? argv[2] : "exact";
    long calls = 0;
    std::string only;
    for (int i = 3; i + 1 < argc; i += 2) {
      const std::string a = argv[i];
      if (a == "--calls")
        calls = std::atol(argv[i + 1]);
      else if (a == "--case")
        only = argv[i + 1];
      else
        throw std::invalid_argument("unknown option " + a);
    }
    return run_cases(method, calls, only);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_profile: %s\n", e.what());
    return 1;
  }
}
