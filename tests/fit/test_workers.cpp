// engine/pool (the fit's residual pool): the pool hands out every index exactly once per run, on every thread,
// and an objective evaluated through it is the same number as the serial one.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "fit/problem.hpp"
#include "engine/pool.hpp"

using namespace luding::fit;
using luding::engine::pool_helpers;
using luding::engine::WorkerPool;

TEST_CASE("fit/workers: every index exactly once, over many runs", "[fit][workers]") {
  for (unsigned helpers : {0u, 1u, 3u}) {
    WorkerPool pool(helpers);
    CHECK(pool.helpers() == helpers);
    for (std::size_t n : {0u, 1u, 2u, 7u, 100u}) {
      for (int rep = 0; rep < 50; ++rep) {
        std::vector<std::atomic<int>> hits(n);
        pool.run(n, [&](std::size_t i) { hits[i].fetch_add(1); });
        for (std::size_t i = 0; i < n; ++i) REQUIRE(hits[i].load() == 1);
      }
    }
  }
}

TEST_CASE("fit/workers: the helpers do part of the work", "[fit][workers]") {
  WorkerPool pool(1);
  const auto caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0};
  // Each task waits a little, so the helper (woken at the start of the run) takes some indices.
  pool.run(64, [&](std::size_t) {
    if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  });
  CHECK(elsewhere.load() > 0);
}

TEST_CASE("fit/workers: pool_helpers caps at the tasks and at the engine's one thread limit", "[fit][workers]") {
  CHECK(pool_helpers(1, 100) == 0);
  CHECK(pool_helpers(4, 2) == 1);
  CHECK(pool_helpers(4, 100) == 3);
  CHECK(pool_helpers(64, 100) == 63);  // the fit's own cap of 8 is gone: one limit, kMaxThreads
  CHECK(pool_helpers(0, 1) == 0);
  CHECK_THROWS_AS(pool_helpers(luding::engine::kMaxThreads + 1, 1000), std::invalid_argument);
}

namespace {
// r_i(k1) = sin(i k1): cheap, distinct per datum, so a wrong order or a lost value shows.
class Sine : public Residual {
 public:
  explicit Sine(int i) : Residual({Quantity::restitution, i, 0.1 * i, 0.01, Abscissa::velocity, double(i)}), i_(i) {}
  double model(const luding::model::LawParams& p) const override {
    if (i_ == 13 && p.k1 > 1e4) throw std::runtime_error("datum 13 fails above k1 = 1e4");
    return std::sin(i_ * p.k1 * 1e-3);
  }

 private:
  int i_;
};
}  // namespace

TEST_CASE("fit/workers: parallel residuals give the serial objective, errors name their datum", "[fit][workers]") {
  Problem p;
  p.base.k1 = 1000, p.base.kp = 5000, p.base.kc = 500, p.base.phi_f = 0.05;
  p.free.push_back(FreeParameter{.param = Param::k1, .lo = 100, .hi = 1e5, .scale = {}});
  for (int i = 0; i < 40; ++i) p.residuals.push_back(std::make_shared<Sine>(i));
  Problem q = p;
  q.threads = 3;
  const Evaluator serial(p), parallel(q);
  for (double u : {0.1, 0.3, 0.55, 0.6}) {  // k1 = 10^(2 + 3u) < 1e4 (log scale)
    const Point a = serial.evaluate({u}), b = parallel.evaluate({u});
    REQUIRE(a.model == b.model);
    CHECK(a.chi2 == b.chi2);  // bit for bit: summed in datum order after the parallel part
  }
  CHECK_THROWS_WITH(parallel.evaluate({0.99}), Catch::Contains("targets.restitution[13]"));
}
