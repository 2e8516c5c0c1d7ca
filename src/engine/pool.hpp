#pragma once
// The one thread mechanism (issue 19 item 5): every helper thread of the program starts here,
// on another CPU than its creator (engine/placement.hpp), under one limit (kMaxThreads).
//   parallel_for   independent tasks in chunks from one counter (collide of many velocities,
//                  the sweep's sticking-window bisections, Python restitution)
//   run_workers    `threads` copies of a worker loop (the sweep's ChunkBoard pipeline)
//   WorkerPool     helpers that live as long as their owner (the fit's residuals per objective)
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace luding::engine {

// Worker threads are capped: each costs a stack (8 MB of address space by default) and the
// tasks are independent, so more threads than this only waste memory.
inline constexpr unsigned kMaxThreads = 256;

// Threads for n tasks: 0 means all cores; throws std::invalid_argument above kMaxThreads.
unsigned worker_count(unsigned threads, std::size_t n);

// worker() on the caller and on threads − 1 helpers, joined before it returns. When a helper
// cannot be created (EAGAIN: out of threads or address space) stop() is called, the started ones
// are joined and std::runtime_error says so (never std::terminate). worker must not throw.
void run_workers(unsigned threads, const std::function<void()>& worker, const std::function<void()>& stop);

// Runs task(i) for i in [0, n) on `threads` threads; the first exception is rethrown after all join.
// A thread that cannot be created ends the run with std::runtime_error after the others joined.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& task,
                  const std::function<void()>& after_each = {});

// A pool of threads that lives as long as its owner (the fit): each `run` hands out the indices
// 0 … n−1 to the calling thread and the helpers and returns when every index is done. For tasks
// that are each expensive (the DEM replays of a dt-aware fit, ~75 µs per datum), where a
// per-call thread start (~30 µs) would eat the gain.
class WorkerPool {
 public:
  explicit WorkerPool(unsigned helpers);  // helpers threads besides the caller, placed as above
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

// Helpers of a WorkerPool for `threads` (0: one per core) and n tasks: worker_count − 1, none
// when one thread suffices.
unsigned pool_helpers(unsigned threads, std::size_t n);

}  // namespace luding::engine
