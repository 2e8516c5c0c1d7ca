#include "sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>

namespace luding::engine {

// Indices are handed out in contiguous chunks from one shared counter (one atomic operation per
// chunk, not per index: an exact collision is ~1 µs, so a contended cache line per index costs a
// measurable share of it); chunks of n / (32 threads), at most 256, keep the load balanced.
// after_each runs under the lock only when it is set (a progress callback).
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& task,
                  const std::function<void()>& after_each) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(n, 1)));
  const std::size_t chunk = std::clamp<std::size_t>(n / (32 * std::size_t(threads)), 1, 256);
  alignas(64) std::atomic<std::size_t> next{0};  // own cache line: written once per chunk
  alignas(64) std::atomic<bool> stop{false};      // read before every index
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
          if (report) {  // may throw too (an interrupt from the Python module): stops the run alike
            std::lock_guard<std::mutex> g(lock);
            after_each();
          }
        } catch (...) {
          std::lock_guard<std::mutex> g(lock);
          if (!error) error = std::current_exception();
          stop = true;  // stop handing out work
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

namespace {
model::CollisionResult run(const model::LawParams& p, model::Scene s, double v, const SolverConfig& c, bool events) {
  s.approach_speed = v;
  model::CollisionResult r = collide(p, s, c);
  if (!events) r.events.clear(), r.events.shrink_to_fit();
  return r;
}

// Bisection in log v on the stuck flag between lo (stuck == lo_stuck) and hi (the other).
double locate_transition(const model::LawParams& p, const model::Scene& s, const SolverConfig& c, double lo,
                         double hi, bool lo_stuck, double rel_tol, std::atomic<long>& count) {
  while ((hi - lo) > rel_tol * lo) {
    const double mid = std::sqrt(lo * hi);
    if (mid <= lo || mid >= hi) break;
    ++count;
    (run(p, s, mid, c, false).stuck == lo_stuck ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

SweepResult sweep(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                  const SolverConfig& c, const SweepOptions& o) {
  SweepResult r;
  r.velocities = velocities;
  r.points.resize(velocities.size());
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<long> count{long(velocities.size())};  // the grid, plus every bisection step below
  std::size_t done = 0;
  parallel_for(velocities.size(), o.threads, [&](std::size_t i) {
    r.points[i] = run(p, base, velocities[i], c, o.keep_events);
  }, o.progress ? std::function<void()>([&] { o.progress(++done, velocities.size()); }) : std::function<void()>());
  // Transitions of the stuck flag between neighbours in increasing velocity.
  std::vector<std::size_t> order(velocities.size());
  std::iota(order.begin(), order.end(), 0);
  // Serial work limits the 2-core speed-up: a sweep given in increasing order is not sorted again.
  if (!std::is_sorted(velocities.begin(), velocities.end()))
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return velocities[a] < velocities[b]; });
  std::vector<std::size_t> edges;  // index k into order: transition between order[k] and order[k+1]
  for (std::size_t k = 0; k + 1 < order.size(); ++k)
    if (r.points[order[k]].stuck != r.points[order[k + 1]].stuck) edges.push_back(k);
  std::vector<double> at(edges.size());
  parallel_for(edges.size(), o.threads, [&](std::size_t e) {
    const std::size_t a = order[edges[e]], b = order[edges[e] + 1];
    at[e] = locate_transition(p, base, c, velocities[a], velocities[b], r.points[a].stuck, o.window_rel_tol, count);
  });
  // Windows: runs of stuck points, bounded by transitions or by the ends of the range.
  bool open = !order.empty() && r.points[order.front()].stuck;
  double start = open ? velocities[order.front()] : 0.0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (open) r.sticking_windows.emplace_back(start, at[e]);
    else start = at[e];
    open = !open;
  }
  if (open) r.sticking_windows.emplace_back(start, velocities[order.back()]);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.collisions = count;
  return r;
}

}  // namespace luding::engine
