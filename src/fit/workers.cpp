#include "workers.hpp"

#include <algorithm>

namespace luding::fit {

WorkerPool::WorkerPool(unsigned helpers) {
  threads_.reserve(helpers);
  try {
    for (unsigned t = 0; t < helpers; ++t) threads_.emplace_back([this] { loop(); });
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

unsigned pool_helpers(unsigned threads, std::size_t n) {
  constexpr unsigned kMaxThreads = 8;  // residual lists are short: more threads only wait
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>({threads, kMaxThreads, unsigned(std::max<std::size_t>(n, 1))});
  return threads - 1;
}

}  // namespace luding::fit
