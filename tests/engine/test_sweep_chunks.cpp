// sweep_chunks (engine/sweep.hpp): every chunk handed over once, from any worker, never more than
// kChunksAhead ahead of the lowest missing one; the same numbers and windows as the whole sweep in
// memory and on any number of threads.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "engine/sweep.hpp"
#include "section5.hpp"

using namespace luding;

namespace {
struct Sticky {  // tests/section5.hpp: cases/sweep-sticking.json
  model::LawParams p = testing::sticking_law();
  model::Scene s;
  Sticky() { s.pair = testing::sticking_pair(); }
};
using testing::log_range;
}  // namespace

TEST_CASE("sweep_chunks hands over every chunk once, at most kChunksAhead ahead, and keeps no points", "[sweep]") {
  const Sticky x;
  // Many chunks, and a last one that is not full: 3 · kChunksAhead · kChunkPoints + 3 points.
  const std::vector<double> v = log_range(1e-3, 10, 3 * engine::kChunksAhead * engine::kChunkPoints + 3);
  engine::SweepOptions o;
  o.threads = 1;
  const engine::SweepResult whole = engine::sweep(x.p, x.s, v, engine::SolverConfig{}, o);
  for (unsigned threads : {1u, 2u, 3u}) {
    o.threads = threads;
    std::mutex lock;  // the sink runs on every worker
    std::vector<int> seen(engine::chunk_count(v.size()));
    std::size_t lowest_missing = 0, furthest_ahead = 0, progress = 0, total_seen = 0, progress_calls = 0;
    bool same = true, progress_grows = true;
    o.progress = [&](std::size_t done, std::size_t total) {
      progress_grows = progress_grows && done > progress;
      progress = done, total_seen = total, ++progress_calls;
    };
    const engine::SweepSummary s =
        engine::sweep_chunks(x.p, x.s, v, engine::SolverConfig{}, o, [&](std::size_t k, std::size_t first, auto chunk) {
          std::lock_guard<std::mutex> g(lock);
          CHECK(first == k * engine::kChunkPoints);
          CHECK(chunk.size() == std::min(engine::kChunkPoints, v.size() - first));
          for (std::size_t i = 0; i < chunk.size(); ++i)
            same = same && chunk[i].restitution == whole.points[first + i].restitution &&
                   chunk[i].stuck == whole.points[first + i].stuck;
          ++seen[k];
          furthest_ahead = std::max(furthest_ahead, k - lowest_missing);
          while (lowest_missing < seen.size() && seen[lowest_missing]) ++lowest_missing;
        });
    CHECK(same);
    CHECK(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
    CHECK(furthest_ahead < engine::kChunksAhead);
    CHECK(progress_grows);
    CHECK(progress == v.size());
    CHECK(total_seen == v.size());
    CHECK(progress_calls <= seen.size());
    CHECK(s.sticking_windows == whole.sticking_windows);
    REQUIRE(s.sticking_windows.size() == 1);
    CHECK(s.collisions == whole.collisions);
    CHECK(s.seconds > 0.0);
  }
}

TEST_CASE("an exception in a chunk stops the sweep and reaches the caller", "[sweep]") {
  const Sticky x;
  const std::vector<double> v = log_range(1e-3, 10, 40 * engine::kChunkPoints);
  for (unsigned threads : {1u, 2u}) {
    engine::SweepOptions o;
    o.threads = threads;
    std::atomic<int> calls{0};
    CHECK_THROWS_WITH(engine::sweep_chunks(x.p, x.s, v, engine::SolverConfig{}, o,
                                           [&](std::size_t k, std::size_t, auto) {
                                             ++calls;
                                             if (k == 3) throw std::runtime_error("chunk 3 refused");
                                           }),
                      "chunk 3 refused");
    CHECK(calls < int(engine::chunk_count(v.size())));  // the others stopped
  }
}

TEST_CASE("an unsorted sweep finds the same window as the sorted one", "[sweep]") {
  const Sticky x;
  std::vector<double> v = log_range(1e-3, 10, 41);
  const auto sorted = engine::sweep(x.p, x.s, v, engine::SolverConfig{}).sticking_windows;
  std::reverse(v.begin(), v.end());
  CHECK(engine::sweep(x.p, x.s, v, engine::SolverConfig{}).sticking_windows == sorted);
}
