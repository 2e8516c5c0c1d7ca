#pragma once
// Starting worker threads on idle CPUs. Linux places a new thread on its creator's CPU when it
// deems that cache-friendly, and on the 2-core CI machines it then left a sweep's second worker
// sharing the first CPU for ~20 ms (sched_switch trace, docs/benchmarks.md): a short sweep ran
// on one core. A helper is therefore started on the next allowed CPU after its creator's and,
// once it runs there, given back every CPU the process may use, so the scheduler stays free to
// move it later. Without CPU affinity (not Linux) both calls do nothing.
#include <atomic>
#include <thread>

namespace luding::engine {

class Placement {
 public:
  Placement();  // reads the CPUs the process may use and the one the caller runs on

  // Asks the kernel to run helper number `index` (0, 1, …) on the index-th allowed CPU after the
  // caller's, then sets `placed` (always, also when the request failed).
  void start_elsewhere(std::thread& helper, unsigned index, std::atomic<bool>& placed) const;
  // Called first by the helper: waits for `placed`, then allows every CPU of the process again.
  void settle(const std::atomic<bool>& placed) const;
  int origin() const { return here_; }  // the CPU the caller was on (−1: unknown)

 private:
  bool usable_ = false;
  int here_ = -1;
  int cpus_[256] = {};  // the allowed CPUs, in order
  int count_ = 0;
};

}  // namespace luding::engine
