#pragma once
// Own timing loop of the work-precision benchmark (docs/benchmarks.md "How the numbers are taken"):
// a warm-up batch that also calibrates the batch length, then `repeats` batches of the same length
// on std::chrono::steady_clock; the reported cost is the MINIMUM per-call time over the batches
// (the least disturbed by other processes), the median shows the noise. The thread's CPU time
// (CLOCK_THREAD_CPUTIME_ID) is taken alongside: on a shared machine a batch is preempted, which
// inflates wall time but not CPU time; on an idle machine the two agree.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace luding::bench {

struct TimingOptions {
  double min_batch_seconds = 0.02;  // a batch is repeated calls lasting at least this long
  int repeats = 5;                  // batches after the warm-up / calibration
  double slow_call_seconds = 0.5;   // one call slower than this: 1 call per batch, 2 repeats
};

struct Timing {
  double min = 0.0;      // wall seconds per call, minimum over batches
  double median = 0.0;   // wall seconds per call, median over batches
  double cpu_min = 0.0;  // thread CPU seconds per call, minimum over batches
  long calls = 0;        // calls per batch
  int batches = 0;
  double cost(bool cpu) const { return cpu ? cpu_min : min; }
};

inline double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
inline double process_cpu_seconds() {  // all threads of the process (sweep scaling)
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// f() runs one call and returns a value that is accumulated into a sink, so it cannot be elided.
template <class F>
Timing time_calls(F&& f, const TimingOptions& o) {
  volatile double sink = 0.0;
  double cpu = 0.0;
  auto batch = [&](long n) {
    const double c0 = thread_cpu_seconds(), t0 = now_seconds();
    double acc = 0.0;
    for (long i = 0; i < n; ++i) acc += f();
    const double t = now_seconds() - t0;
    cpu = thread_cpu_seconds() - c0;
    sink = sink + acc;
    return t;
  };
  long n = 1;
  double t = batch(n);  // warm-up (caches, lazy allocations), then grow to the batch length
  while (t < o.min_batch_seconds && t < o.slow_call_seconds) {
    const double grow = t > 0.0 ? 1.3 * o.min_batch_seconds / t : 10.0;
    n = std::max(n + 1, static_cast<long>(std::ceil(n * std::min(grow, 100.0))));
    t = batch(n);
  }
  const int repeats = t / n > o.slow_call_seconds ? std::min(o.repeats, 2) : o.repeats;
  std::vector<double> per_call;
  Timing out;
  out.cpu_min = INFINITY;
  for (int r = 0; r < repeats; ++r) {
    per_call.push_back(batch(n) / n);
    out.cpu_min = std::min(out.cpu_min, cpu / n);
  }
  std::sort(per_call.begin(), per_call.end());
  out.min = per_call.front();
  out.median = per_call[per_call.size() / 2];
  out.calls = n;
  out.batches = repeats;
  return out;
}

}  // namespace luding::bench
