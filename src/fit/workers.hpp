#pragma once
// A pool of threads that lives as long as the fit: each `run` hands out the indices 0 … n−1 to
// the calling thread and the helpers and returns when every index is done. Used to evaluate the
// residuals of one objective call in parallel when each is expensive (the DEM replays of a
// dt-aware fit, ~75 µs per datum); a per-call thread start (~30 µs) would eat that gain.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace luding::fit {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned helpers);  // helpers threads besides the caller
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // task(i) for every i < n, each exactly once, on any thread; task must not throw.
  void run(std::size_t n, const std::function<void(std::size_t)>& task);
  unsigned helpers() const { return unsigned(threads_.size()); }

 private:
  void loop();
  void drain(std::size_t n, const std::function<void(std::size_t)>& task);

  std::mutex serial_;  // one run at a time
  std::mutex m_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t n_ = 0, next_ = 0;  // next_ under m_: one lock per index is cheap next to a replay
  std::uint64_t generation_ = 0;
  unsigned finished_ = 0;  // helpers done with the current generation
  bool quit_ = false;
};

// Helpers for `threads` (0: one per core, at most 8) and n tasks: none when one thread suffices.
unsigned pool_helpers(unsigned threads, std::size_t n);

}  // namespace luding::fit
