// sweep_blocks (engine/sweep.hpp): points handed over in order, in blocks of at most
// kBlockPerThread per thread, the same numbers and windows as the whole sweep in memory and on
// any number of threads.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/sweep.hpp"

using namespace luding;

namespace {
// cases/sweep-sticking.json: kc/k1 = 2, so a sticking window opens inside 1 mm/s .. 10 m/s.
struct Sticky {
  model::LawParams p;
  model::Scene s;
  Sticky() {
    p.k1 = 1000;
    p.kp = 5000;
    p.kc = 2000;
    p.phi_f = 0.05;
    p.a12 = 1e-3;
    s.pair = {4.18879020478639e-6, 5e-4};
  }
};

std::vector<double> log_range(double a, double b, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = a * std::pow(b / a, double(i) / double(n - 1));
  return v;
}
}  // namespace

TEST_CASE("sweep_blocks hands over consecutive blocks in index order and keeps no points", "[sweep]") {
  const Sticky x;
  // More than one block on two threads: 2 · kBlockPerThread + 3 points.
  const std::vector<double> v = log_range(1e-3, 10, 2 * engine::kBlockPerThread + 3);
  engine::SweepOptions o;
  o.threads = 1;
  const engine::SweepResult whole = engine::sweep(x.p, x.s, v, engine::SolverConfig{}, o);
  for (unsigned threads : {1u, 2u}) {
    o.threads = threads;
    std::size_t next = 0, blocks = 0, progress = 0, total_seen = 0;
    bool same = true;
    o.progress = [&](std::size_t done, std::size_t total) {
      progress = done;
      total_seen = total;
    };
    const engine::SweepSummary s =
        engine::sweep_blocks(x.p, x.s, v, engine::SolverConfig{}, o, [&](std::size_t first, auto block) {
          CHECK(first == next);
          CHECK(block.size() <= engine::kBlockPerThread * threads);
          for (std::size_t i = 0; i < block.size(); ++i)
            same = same && block[i].restitution == whole.points[first + i].restitution &&
                   block[i].stuck == whole.points[first + i].stuck;
          next += block.size();
          ++blocks;
        });
    CHECK(same);
    CHECK(next == v.size());
    CHECK(progress == v.size());
    CHECK(total_seen == v.size());
    CHECK(blocks == (v.size() + engine::kBlockPerThread * threads - 1) / (engine::kBlockPerThread * threads));
    CHECK(s.sticking_windows == whole.sticking_windows);
    REQUIRE(s.sticking_windows.size() == 1);
    CHECK(s.collisions == whole.collisions);
  }
}

TEST_CASE("an unsorted sweep finds the same window as the sorted one", "[sweep]") {
  const Sticky x;
  std::vector<double> v = log_range(1e-3, 10, 41);
  const auto sorted = engine::sweep(x.p, x.s, v, engine::SolverConfig{}).sticking_windows;
  std::reverse(v.begin(), v.end());
  CHECK(engine::sweep(x.p, x.s, v, engine::SolverConfig{}).sticking_windows == sorted);
}
