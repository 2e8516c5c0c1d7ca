#include "pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>

#include "placement.hpp"

namespace luding::engine {

unsigned worker_count(unsigned threads, std::size_t n) {
  if (threads > kMaxThreads)
    throw std::invalid_argument("threads: " + std::to_string(threads) + " is above the limit of " +
                                std::to_string(kMaxThreads));
  if (threads == 0) threads = std::clamp(std::thread::hardware_concurrency(), 1u, kMaxThreads);
  return unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
}

namespace {
// threads − 1 helpers running worker; when one cannot be created (EAGAIN: out of threads or
// address space) the others are stopped and joined, and the failure is an error, never terminate.
// Each helper starts on another CPU than the caller (engine/placement.hpp).
template <class Worker, class Stop>
std::vector<std::thread> start_pool(unsigned helpers, Worker& worker, Stop stop) {
  std::vector<std::thread> pool;
  pool.reserve(helpers);
  const auto place = std::make_shared<const Placement>();  // the CPUs, and the one the caller is on
  try {
    for (unsigned t = 0; t < helpers; ++t) {
      auto placed = std::make_shared<std::atomic<bool>>(false);  // outlives this function: the helper reads it
      pool.emplace_back([&worker, place, placed] {
        place->settle(*placed);
        worker();
      });
      place->start_elsewhere(pool.back(), t, *placed);
    }
  } catch (const std::system_error& e) {
    stop();
    for (auto& t : pool) t.join();
    throw std::runtime_error("cannot start worker thread " + std::to_string(pool.size() + 2) + " of " +
                             std::to_string(helpers + 1) + " (" + e.what() + "); use fewer --threads");
  }
  return pool;
}
}  // namespace

void run_workers(unsigned threads, const std::function<void()>& worker, const std::function<void()>& stop) {
  std::vector<std::thread> pool = start_pool(threads - 1, worker, stop);
  worker();
  for (auto& t : pool) t.join();
}

// Indices are handed out in contiguous chunks from one shared counter (one atomic operation per
// chunk, not per index: an exact collision is ~1 µs, so a contended cache line per index costs a
// measurable share of it); chunks of n / (32 threads), at most 256, keep the load balanced.
// after_each runs under the lock only when it is set (a progress callback).
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& task,
                  const std::function<void()>& after_each) {
  threads = worker_count(threads, n);
  const std::size_t chunk = std::clamp<std::size_t>(n / (32 * std::size_t(threads)), 1, 256);
  alignas(64) std::atomic<std::size_t> next{0};  // own cache line: written once per chunk
  alignas(64) std::atomic<bool> stop{false};     // read before every index
  std::mutex lock;
  std::exception_ptr error;
  const bool report = static_cast<bool>(after_each);
  auto worker = [&] {
    while (!stop.load(std::memory_order_relaxed)) {
      const std::size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + chunk);
      for (std::size_t i = begin; i < end && !stop.load(std::memory_order_relaxed); ++i) {
        try {
          task(i);
        } catch (...) {
          std::lock_guard<std::mutex> g(lock);
          if (!error) error = std::current_exception();
          stop = true;  // stop handing out work
        }
        if (report) {
          std::lock_guard<std::mutex> g(lock);
          after_each();
        }
      }
    }
  };
  run_workers(threads, worker, [&] { stop = true; });
  if (error) std::rethrow_exception(error);
}



WorkerPool::WorkerPool(unsigned helpers) {
  threads_.reserve(helpers);
  const auto place = std::make_shared<const Placement>();
  try {
    for (unsigned t = 0; t < helpers; ++t) {
      auto placed = std::make_shared<std::atomic<bool>>(false);  // the helper reads it after this returns
      threads_.emplace_back([this, place, placed] {
        place->settle(*placed);
        loop();
      });
      place->start_elsewhere(threads_.back(), t, *placed);
    }
  } catch (...) {  // out of threads: run with those that started (at worst the caller alone)
  }
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> g(m_);
    quit_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerPool::drain(std::size_t n, const std::function<void(std::size_t)>& task) {
  for (;;) {
    std::size_t i;
    {
      std::lock_guard<std::mutex> g(m_);
      if (next_ >= n) return;
      i = next_++;
    }
    task(i);
  }
}

void WorkerPool::loop() {
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> g(m_);
  for (;;) {
    wake_.wait(g, [&] { return quit_ || generation_ != seen; });
    if (quit_) return;
    seen = generation_;
    const std::function<void(std::size_t)>* task = task_;
    const std::size_t n = n_;
    g.unlock();
    drain(n, *task);
    g.lock();
    if (++finished_ == threads_.size()) done_.notify_one();
  }
}

void WorkerPool::run(std::size_t n, const std::function<void(std::size_t)>& task) {
  std::lock_guard<std::mutex> serial(serial_);
  if (threads_.empty() || n < 2) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> g(m_);
    task_ = &task, n_ = n, next_ = 0, finished_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  drain(n, task);
  // Every helper checks in for this generation before `task` may go out of scope.
  std::unique_lock<std::mutex> g(m_);
  done_.wait(g, [&] { return finished_ == threads_.size(); });
}

unsigned pool_helpers(unsigned threads, std::size_t n) { return worker_count(threads, n) - 1; }

}  // namespace luding::engine
