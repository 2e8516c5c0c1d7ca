// Micro-benchmarks (Google Benchmark, docs/benchmarks.md "Micro-benchmarks"): one force-law
// evaluation, the switching functions of one branch, one collision per method, a 1e5-cycle
// quasi-static curve, sweep throughput on 1 and 2 threads. Each benchmark also reports the
// minimum over repetitions ("_min"), the statistic docs/benchmarks.md quotes.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cases.hpp"
#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "measure.hpp"
#include "model/law.hpp"
#include "model/switching.hpp"
#include "section5.hpp"
#include "timing.hpp"

namespace lb = luding::bench;
namespace model = luding::model;
namespace engine = luding::engine;

namespace {

double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

const lb::Case& case_named(const char* name) {
  static const std::vector<lb::Case> cases = lb::standard_cases();
  for (const lb::Case& c : cases)
    if (c.name == name) return c;
  return cases.front();
}

// model.md §5 parameters (tests/section5.hpp: δ* = 0.03125) on the unloading line after
// δmax = 0.02 (k2 = 356, δ0 = 0.01438): δ sweeps the line and the adhesive branch from 0.016 to
// 0.005 in steps of 1e-7, then again.
struct UnloadingSweep {
  model::LawParams p = luding::testing::table();
  model::History h{0.02};
  double d = 0.016;
  void advance() { d = d > 0.005 ? d - 1e-7 : 0.016; }
};

void BM_HystereticForce(benchmark::State& st) {
  UnloadingSweep u;
  for (auto _ : st) {
    const model::HysteresisResult r = model::hysteretic_force(u.p, u.h, u.d);
    benchmark::DoNotOptimize(r);
    u.advance();
  }
}
BENCHMARK(BM_HystereticForce)->ComputeStatistics("min", min_of);

// One switching function on the unloading branch (what one event test evaluates).
void BM_SwitchValue(benchmark::State& st) {
  UnloadingSweep u;
  for (auto _ : st) {
    benchmark::DoNotOptimize(model::switch_value(u.p, u.h, model::Switch::adhesion, u.d, -0.1, 0.0));
    u.advance();
  }
}
BENCHMARK(BM_SwitchValue)->ComputeStatistics("min", min_of);

// The armed guards of the unloading branch and all their switching values: the per-step event
// test of the GSL loop.
void BM_GuardsAndValues(benchmark::State& st) {
  UnloadingSweep u;
  for (auto _ : st) {
    const model::Guards g = model::guards(u.p, u.h, model::Branch::unloading);
    double s = 0.0;
    for (int i = 0; i < g.count; ++i) s += model::switch_value(u.p, u.h, g.list[i].kind, u.d, -0.1, 0.0);
    benchmark::DoNotOptimize(s);
    u.advance();
  }
}
BENCHMARK(BM_GuardsAndValues)->ComputeStatistics("min", min_of);

// One collision of the adhesive case (kc/k1 = 0.5, undamped, v0 = 0.5 m/s).
void BM_Collide(benchmark::State& st, engine::SolverConfig cfg, const char* name) {
  const lb::Case& c = case_named(name);
  for (auto _ : st) benchmark::DoNotOptimize(engine::collide(c.law, c.scene, cfg).restitution);
}
BENCHMARK_CAPTURE(BM_Collide, exact, lb::exact_config(), "adhesive")->ComputeStatistics("min", min_of);
BENCHMARK_CAPTURE(BM_Collide, rk8pd_1e - 10, lb::gsl_config("rk8pd", 1e-10, 1e-14), "adhesive")
    ->ComputeStatistics("min", min_of);
BENCHMARK_CAPTURE(BM_Collide, verlet_tc_over_50, lb::verlet_config(50), "adhesive")->ComputeStatistics("min", min_of);

// 1e5 load–unload cycles 0.005 ↔ 0.02 (unloading into the adhesive branch and reloading).
void BM_QuasiStaticCurve(benchmark::State& st) {
  const model::LawParams p = luding::testing::table();
  std::vector<double> path{0.0};
  for (int i = 0; i < 100000; ++i) path.push_back(0.02), path.push_back(0.005);
  for (auto _ : st) benchmark::DoNotOptimize(engine::quasi_static_curve(p, path).vertices.size());
  st.counters["cycles"] = 1e5;
}
BENCHMARK(BM_QuasiStaticCurve)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", min_of);

// engine::sweep over n velocities 0.01 .. 1 m/s (kc0 case: no sticking windows, so no serial
// bisection); n = 20000 for exact, 2000 for GSL, so that thread start-up is a small part.
// Wall time (UseRealTime); the rate of the fastest repetition is the "_max" row of collisions_per_s.
// The CPU column is the CPU time of the whole process (all threads): on a loaded machine, equal
// CPU per collision on 1 and 2 threads shows the sweep itself adds no contention.
void BM_Sweep(benchmark::State& st, engine::SolverConfig cfg, int n) {
  const lb::Case& c = case_named("kc0");
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(0.01 * std::pow(100.0, i / (n - 1.0)));
  engine::SweepOptions o;
  o.threads = static_cast<unsigned>(st.range(0));
  long collisions = 0;
  const double cpu0 = lb::process_cpu_seconds();
  for (auto _ : st) collisions += engine::sweep(c.law, c.scene, v, cfg, o).collisions;
  st.counters["collisions_per_s"] = benchmark::Counter(double(collisions), benchmark::Counter::kIsRate);
  // The 2-core figure of docs/benchmarks.md: equal on 1 and 2 threads when the sweep adds no
  // contention (also on a machine without an idle core, where the wall rate cannot scale).
  st.counters["cpu_us_per_collision"] = 1e6 * (lb::process_cpu_seconds() - cpu0) / double(std::max(collisions, 1L));
}
// 1 and 2 threads, wall time and the CPU of the process, the fastest and slowest repetition.
void sweep_settings(benchmark::internal::Benchmark* b) {
  b->Arg(1)
      ->Arg(2)
      ->UseRealTime()
      ->MeasureProcessCPUTime()
      ->Unit(benchmark::kMillisecond)
      ->ComputeStatistics("min", min_of)
      ->ComputeStatistics("max", max_of);
}
BENCHMARK_CAPTURE(BM_Sweep, exact, lb::exact_config(), 20000)->Apply(sweep_settings);
BENCHMARK_CAPTURE(BM_Sweep, rk8pd_1e - 10, lb::gsl_config("rk8pd", 1e-10, 1e-14), 2000)->Apply(sweep_settings);

}  // namespace

BENCHMARK_MAIN();
