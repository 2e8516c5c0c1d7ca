// engine/phase_runs.hpp: the one loop of `dem.phase average` — the start offsets it replays and
// the sums every caller forms its means from, on a stand-in replay whose results are chosen here.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "engine/phase_runs.hpp"

using namespace luding;

namespace {
// v0 = 2 m/s, dt = 1e-6 s: the offsets are k/phases × 2e-6 m on top of the gap 1e-5 m.
dem::ReplaySetup setup() {
  dem::ReplaySetup s;
  s.start_gap = 1e-5;
  s.v0 = 2.0;
  s.dt = 1e-6;
  return s;
}
}  // namespace

TEST_CASE("phase runs: the start offsets (k/phases) v0 dt and the sums of e_n, e_t and the angle", "[engine][replay]") {
  const dem::ReplaySetup s = setup();
  // Phase k: e_n = 0.5 + 0.1 k, e_t = 0.2 k, angle 10 k; phase 2 sticks (e_n 0, e_t and the angle
  // NaN as a stuck replay leaves them).
  std::vector<double> gaps;
  const engine::PhaseRuns runs = engine::run_phases(s, 4, "test", [&](double gap) {
    const int k = int(gaps.size());
    gaps.push_back(gap);
    model::CollisionResult r;
    r.stuck = k == 2;
    r.restitution = r.stuck ? 0.0 : 0.5 + 0.1 * k;
    r.restitution_tangential = r.stuck ? NAN : 0.2 * k;
    r.rebound_angle_deg = r.stuck ? NAN : 10.0 * k;
    r.contact_time = 1.0 + k;  // to tell which phase `first` is
    return r;
  });
  REQUIRE(gaps.size() == 4);
  for (int k = 0; k < 4; ++k) CHECK(gaps[k] == s.start_gap + (double(k) / 4) * s.v0 * s.dt);
  CHECK(gaps[0] == s.start_gap);  // k = 0 is the setup as given
  CHECK(runs.first.contact_time == 1.0);
  CHECK(runs.first.restitution == 0.5);  // as it ran, not the mean
  CHECK(runs.spread.count == 4);
  CHECK(runs.spread.stuck == 1);
  CHECK(runs.apart() == 3);
  CHECK(runs.spread.min == 0.0);  // the stuck phase
  CHECK(runs.spread.max == Approx(0.8));
  CHECK(runs.e_n == Approx(0.5 + 0.6 + 0.0 + 0.8));
  CHECK(runs.mean_e_n() == Approx((0.5 + 0.6 + 0.8) / 4));
  CHECK(runs.e_t == Approx(0.0 + 0.2 + 0.6));  // the separated phases only: no NaN
  CHECK(runs.angle == Approx(0.0 + 10.0 + 30.0));
}

TEST_CASE("phase runs: one phase is the replay as given; fewer is refused by name", "[engine][replay]") {
  const dem::ReplaySetup s = setup();
  int calls = 0;
  const auto one = [&](double gap) {
    ++calls;
    model::CollisionResult r;
    r.restitution = gap;  // carries the gap out
    return r;
  };
  const engine::PhaseRuns runs = engine::run_phases(s, 1, "test", one);
  CHECK(calls == 1);
  CHECK(runs.first.restitution == s.start_gap);
  CHECK(runs.spread.min == runs.spread.max);
  CHECK_THROWS_WITH(engine::run_phases(s, 0, "dem oblique replay", one), "dem oblique replay: phases must be >= 1");
  CHECK(calls == 1);
}
