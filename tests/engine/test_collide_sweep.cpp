// Dispatch by solver.method and the sweep's sticking windows against the closed-form onset
// v_s1 = v* k1 (k1 + kc)/(kc (kp − k1)) and re-bounce v_r2 (model.md §4, kp_line, undamped).
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/collide.hpp"
#include "engine/sweep.hpp"
#include "section5.hpp"

using namespace luding;
using Catch::Matchers::WithinRel;

namespace {
struct Setup {
  model::LawParams p;
  model::Scene s;
};
Setup sticky() {
  Setup x;
  x.p = testing::sticking_law();  // tests/section5.hpp: cases/sweep-sticking.json
  x.s.pair = testing::sticking_pair();
  x.s.approach_speed = 0.5;
  return x;
}
double v_star(const Setup& x) { return model::delta_star(x.p) * std::sqrt(x.p.k1 / x.s.pair.m_eff); }
}  // namespace

TEST_CASE("auto picks the exact solver head-on and a GSL stepper when oblique", "[collide]") {
  Setup x = sticky();
  engine::SolverConfig c;
  CHECK(engine::resolve_method(x.p, x.s, c) == "exact");
  x.s.angle_deg = 30;
  x.s.tangential = {0.3, 1000, 0, 2.0 / 7 * x.s.pair.m_eff, 1, 1};
  CHECK(engine::resolve_method(x.p, x.s, c) != "exact");
  c.method = {engine::MethodFamily::exact};
  CHECK_THROWS_AS(engine::collide(x.p, x.s, c), std::invalid_argument);
  CHECK_FALSE(engine::method_by_name("rk9000"));  // an unknown name never reaches the engine
}

TEST_CASE("sweep: sticking window bounds match the closed forms to 1e-9", "[sweep]") {
  const Setup x = sticky();
  std::vector<double> v;
  for (int i = 0; i <= 20; ++i) v.push_back(0.01 * std::pow(1000.0, i / 20.0));
  const engine::SweepResult r = engine::sweep(x.p, x.s, v, engine::SolverConfig{});
  REQUIRE(r.sticking_windows.size() == 1);
  const double k1 = x.p.k1, kp = x.p.kp, kc = x.p.kc, vs = v_star(x);
  const double v_s1 = vs * k1 * (k1 + kc) / (kc * (kp - k1));
  const double v_r2 = vs * std::sqrt((1 - k1 / kp) + kc * (kp - k1) * (kp - k1) / (k1 * kp * (kp + kc)));
  CHECK_THAT(r.sticking_windows[0].first, WithinRel(v_s1, 2e-9));
  CHECK_THAT(r.sticking_windows[0].second, WithinRel(v_r2, 2e-9));
  CHECK(r.collisions > long(v.size()));
  // Same points on one thread as on all cores.
  engine::SweepOptions one;
  one.threads = 1;
  const engine::SweepResult r1 = engine::sweep(x.p, x.s, v, engine::SolverConfig{}, one);
  for (std::size_t i = 0; i < v.size(); ++i) CHECK(r1.points[i].restitution == r.points[i].restitution);
}

TEST_CASE("sweep: a window open at the top ends at the last velocity", "[sweep]") {
  Setup x = sticky();
  x.p.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;  // no re-bounce (numerics.md)
  const std::vector<double> v{0.1, 1.0, 3.0, 10.0};
  const engine::SweepResult r = engine::sweep(x.p, x.s, v, engine::SolverConfig{});
  REQUIRE(r.sticking_windows.size() == 1);
  CHECK(r.sticking_windows[0].second == 10.0);
}

TEST_CASE("parallel_for rethrows the first exception", "[sweep]") {
  CHECK_THROWS_AS(engine::parallel_for(10, 2,
                                       [](std::size_t i) {
                                         if (i == 3) throw std::runtime_error("x");
                                       }),
                  std::runtime_error);
}

TEST_CASE("parallel_for runs every index exactly once, in chunks, with after_each per index", "[sweep]") {
  // Chunks of n / (32 threads) (at most 256): sizes around and below one chunk per thread too.
  for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(64), std::size_t(20011)}) {
    for (unsigned threads : {1u, 2u, 3u}) {
      std::vector<std::atomic<int>> hits(n);
      long calls = 0;  // after_each runs under parallel_for's lock
      engine::parallel_for(
          n, threads, [&](std::size_t i) { ++hits[i]; }, [&] { ++calls; });
      long once = 0;
      for (const auto& h : hits) once += h.load() == 1;
      CHECK(once == long(n));
      CHECK(calls == long(n));
    }
  }
}

TEST_CASE("parallel_for stops handing out work after an exception", "[sweep]") {
  std::atomic<long> ran{0};
  CHECK_THROWS_AS(engine::parallel_for(100000, 2,
                                       [&](std::size_t i) {
                                         ++ran;
                                         if (i == 10) throw std::runtime_error("x");
                                       }),
                  std::runtime_error);
  // At most the chunks already taken finish (≤ 256 indices per thread beyond the failing one).
  CHECK(ran.load() < 100000);
}

TEST_CASE("sweep counts the grid and the bisection collisions", "[sweep]") {
  const Setup x = sticky();
  const std::vector<double> v{0.01, 0.1, 1.0};
  engine::SweepOptions o;
  o.window_rel_tol = 1e300;  // no bisection step: exactly the grid
  CHECK(engine::sweep(x.p, x.s, v, engine::SolverConfig{}, o).collisions == 3);
}
