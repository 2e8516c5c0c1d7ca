#include "sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

namespace luding::engine {

namespace {
model::CollisionResult run(const model::LawParams& p, model::Scene s, double v, const SolverConfig& c, bool events,
                           double angle_deg = NAN) {
  s.approach_speed = v;
  if (!std::isnan(angle_deg)) s.angle_deg = angle_deg;  // an angle sweep's point
  model::CollisionResult r = collide(p, s, c);
  if (!events) r.events.clear(), r.events.shrink_to_fit();
  return r;
}

// Bisection in log v on the stuck flag between lo (stuck == lo_stuck) and hi (the other).
double locate_transition(const model::LawParams& p, const model::Scene& s, const SolverConfig& c, double lo, double hi,
                         bool lo_stuck, double rel_tol, std::atomic<long>& count) {
  while ((hi - lo) > rel_tol * lo) {
    const double mid = std::sqrt(lo * hi);
    if (mid <= lo || mid >= hi) break;
    ++count;
    (run(p, s, mid, c, false).stuck == lo_stuck ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Windows: runs of stuck points in increasing velocity, bounded by the transitions of the stuck
// flag between neighbours (located by bisection) or by the ends of the range.
std::vector<std::pair<double, double>> sticking_windows(const model::LawParams& p, const model::Scene& base,
                                                        const std::vector<double>& velocities,
                                                        const std::vector<char>& stuck, const SolverConfig& c,
                                                        const SweepOptions& o, std::atomic<long>& count) {
  // Serial work limits the 2-core speed-up: a sweep given in increasing order (the usual case)
  // is scanned as it is, without an index array (zeroing and faulting 8 bytes per point).
  const std::size_t n = velocities.size();
  std::vector<std::size_t> order;
  if (!std::is_sorted(velocities.begin(), velocities.end())) {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return velocities[a] < velocities[b]; });
  }
  const auto rank = [&](std::size_t k) { return order.empty() ? k : order[k]; };  // k-th slowest point
  std::vector<std::size_t> edges;  // rank k: a transition between ranks k and k + 1
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (stuck[rank(k)] != stuck[rank(k + 1)]) edges.push_back(k);
  std::vector<double> at(edges.size());
  parallel_for(edges.size(), o.threads, [&](std::size_t e) {
    const std::size_t a = rank(edges[e]), b = rank(edges[e] + 1);
    at[e] = locate_transition(p, base, c, velocities[a], velocities[b], stuck[a] != 0, o.window_rel_tol, count);
  });
  std::vector<std::pair<double, double>> windows;
  bool open = n > 0 && stuck[rank(0)];
  double start = open ? velocities[rank(0)] : 0.0;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (open)
      windows.emplace_back(start, at[e]);
    else
      start = at[e];
    open = !open;
  }
  if (open) windows.emplace_back(start, velocities[rank(n - 1)]);
  return windows;
}
}  // namespace

namespace {
// The chunks' hand-out and hand-back: a worker takes the next chunk once it is less than
// kChunksAhead after the lowest one not handed back (`done` is the count of chunks handed back
// in order), and stops when the sweep is stopped.
class ChunkBoard {
 public:
  explicit ChunkBoard(std::size_t chunks) : back_(chunks) {}

  // The next chunk to compute, or chunks() when there is none (all taken, or stopped).
  std::size_t take() {
    const std::size_t k = next_.fetch_add(1, std::memory_order_relaxed);
    if (k >= back_.size()) return back_.size();
    std::unique_lock<std::mutex> g(lock_);
    moved_.wait(g, [&] { return stop_ || k < done_ + kChunksAhead; });
    return stop_ ? back_.size() : k;
  }
  // Chunk k handed back; returns the points done in order when that count grew (else 0).
  std::size_t handed_back(std::size_t k, std::size_t points) {
    std::lock_guard<std::mutex> g(lock_);
    back_[k] = 1;
    const std::size_t before = done_;
    while (done_ < back_.size() && back_[done_]) ++done_;
    if (done_ == before) return 0;
    moved_.notify_all();
    return std::min(points, done_ * kChunkPoints);
  }
  void stop(std::exception_ptr e) {
    std::lock_guard<std::mutex> g(lock_);
    if (!error_) error_ = e;
    stop_ = true;
    moved_.notify_all();
  }
  std::size_t chunks() const { return back_.size(); }
  void rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  alignas(64) std::atomic<std::size_t> next_{0};
  std::mutex lock_;
  std::condition_variable moved_;
  std::vector<char> back_;
  std::size_t done_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};
}  // namespace

SweepSummary sweep_chunks(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                          const SolverConfig& c, const SweepOptions& o, const ChunkSink& on_chunk) {
  const std::size_t n = velocities.size();
  const unsigned threads = worker_count(o.threads, n);
  std::vector<char> stuck(n);  // each worker writes its own chunks' flags
  ChunkBoard board(chunk_count(n));
  std::mutex lock;  // the progress callback and the busiest worker's seconds
  double collision_seconds = 0.0;
  std::size_t reported = 0;  // points last given to o.progress
  auto worker = [&] {
    std::vector<model::CollisionResult> buffer(std::min(kChunkPoints, n));  // this worker's, reused
    double seconds = 0.0;
    for (std::size_t k; (k = board.take()) < board.chunks();) {
      try {
        const std::size_t first = k * kChunkPoints, m = std::min(kChunkPoints, n - first);
        const auto t0 = Clock::now();
        for (std::size_t i = 0; i < m; ++i)
          buffer[i] = run(p, base, velocities[first + i], c, o.keep_events,
                          o.angles_deg.empty() ? NAN : o.angles_deg[first + i]);
        seconds += since(t0);
        for (std::size_t i = 0; i < m; ++i) stuck[first + i] = buffer[i].stuck;
        on_chunk(k, first, std::span<const model::CollisionResult>(buffer.data(), m));
        const std::size_t done = board.handed_back(k, n);
        if (done && o.progress) {
          std::lock_guard<std::mutex> g(lock);
          if (done > reported) o.progress(reported = done, n);  // two workers may get here out of order
        }
      } catch (...) {
        board.stop(std::current_exception());
        break;
      }
    }
    std::lock_guard<std::mutex> g(lock);
    collision_seconds = std::max(collision_seconds, seconds);
  };
  run_workers(threads, worker, [&] { board.stop(nullptr); });
  board.rethrow();
  SweepSummary s;
  s.seconds = collision_seconds;
  std::atomic<long> count{long(n)};  // the grid, plus every bisection step
  const auto t1 = Clock::now();
  if (o.windows && o.angles_deg.empty()) s.sticking_windows = sticking_windows(p, base, velocities, stuck, c, o, count);
  s.seconds += since(t1);
  s.collisions = count;
  return s;
}

SweepResult sweep(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                  const SolverConfig& c, const SweepOptions& o) {
  SweepResult r;
  r.velocities = velocities;
  r.points.resize(velocities.size());
  static_cast<SweepSummary&>(r) =
      sweep_chunks(p, base, velocities, c, o, [&](std::size_t, std::size_t first, auto chunk) {
        std::copy(chunk.begin(), chunk.end(), r.points.begin() + std::ptrdiff_t(first));
      });
  return r;
}

}  // namespace luding::engine
