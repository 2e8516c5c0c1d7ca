// io/budget.hpp (issue 21, docs/cli.md "Work budget"): the fixed-step work of a case is estimated
// before it runs, never below what the replay really takes, and refused above the limit with
// the keys that set it; a fit's evaluations × data likewise.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "engine/replay.hpp"
#include "dem/replay.hpp"
#include "io/budget.hpp"
#include "io/case.hpp"
#include "io/dem.hpp"
#include "io/error.hpp"
#include "io/target.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
// The LIGGGHTS case of cases/collide-dem-liggghts.json with its `dem` section replaced.
io::Case dem_case(const json& dem) {
  json j = json::parse(R"({"bodies": [{"radius": 0.001, "density": 2500}, {"radius": 0.001, "density": 2500}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5, "coefficientAdhesionStiffness": 2.0,
                "coefficientPlasticityDepth": 0.05, "coefficientRestitution": 0.9},
    "impact": {"velocity": 2.0}})");
  j["dem"] = dem;
  return io::parse_case(j, io::Needs{.mass = true, .impact = true});
}

std::string refusal(const io::Case& c, const std::vector<double>& v) {
  try {
    io::budget::check_case(c, v);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the estimate of a replay is never below the steps it takes", "[budget]") {
  for (const char* code : {"liggghts-luding", "mercurydpm", "yade"}) {
    const io::Case c = dem_case({{"code", code}, {"steps_per_period", 2000}, {"start_gap", 1e-4}});
    const dem::ReplayResult r = engine::replay_result(io::replay_setup(c, 2.0));
    const double estimate = io::budget::fixed_steps(c, {2.0});
    CHECK(estimate >= double(r.steps));
    CHECK(estimate < 1e3 * double(r.steps));  // a bound, not a guess of another order
    CHECK(refusal(c, {2.0}).empty());
  }
  const io::Case exact = io::parse_case(
      json::parse(R"({"bodies": [{"radius": 0.001, "density": 2500}, {"radius": 0.001, "density": 2500}],
        "contact": {"k1": 1000, "kp": 5000, "kc": 0, "phi_f": 0.05}, "impact": {"velocity": 1}})"),
      io::Needs{.mass = true, .impact = true});
  CHECK(io::budget::fixed_steps(exact, {1.0, 2.0}) == 0.0);  // exact / GSL: bounded by the input limits
}

TEST_CASE("phases x steps above the limit is refused with the keys and a short estimate", "[budget]") {
  // 4096 phases (~7 min before issue 21) and a 1e8 steps_per_period replay.
  const io::Case many = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 1e5}, {"phase", "average"},
                                  {"phases", 4096}});
  const std::string why = refusal(many, {2.0});
  CHECK_THAT(why, Contains("dem: estimated work") && Contains("4096 phases × 1 velocity") &&
                      Contains("dem.steps_per_period, dem.phases") && Contains("exceeds the limit of 2e+08 steps"));
  CHECK(why.find("000000000") == std::string::npos);  // short numbers, not 300 digits
  // One replay whose approach alone is 2.5e8 steps (start_gap / (v dt), dt ≈ 1e-9 s): within
  // the replay's own 1e9, above the command's 2e8.
  const io::Case far = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 1e5}, {"start_gap", 0.5}});
  CHECK_THAT(refusal(far, {2.0}), Contains("1 phase × 1 velocity") && Contains("dem.start_gap"));
  // Beyond the 1e9 steps of one replay (dem/replay.cpp): named with the keys, a short number.
  const io::Case stuck = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 1e8}});
  CHECK_THAT(refusal(stuck, {2.0}),
             Contains("dem: a replay at v = 2 m/s may run 2.24e+10 steps") && Contains("dem.steps_per_period"));
  // A sweep multiplies by its velocities.
  const io::Case sweep = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 1e4}, {"phase", "average"},
                                   {"phases", 64}});
  CHECK(refusal(sweep, {2.0}).empty());
  CHECK_THAT(refusal(sweep, std::vector<double>(400, 2.0)), Contains("400 velocities") && Contains("sweep.velocities"));
}

TEST_CASE("a Verlet step far below the contact time is refused before it runs", "[budget]") {
  json j = json::parse(R"({"bodies": [{"radius": 0.001, "density": 2500}, {"radius": 0.001, "density": 2500}],
    "contact": {"k1": 1000, "kp": 5000, "kc": 0, "phi_f": 0.05}, "impact": {"velocity": 1},
    "solver": {"method": "verlet", "dt": 1e-13}})");
  const io::Case c = io::parse_case(j, io::Needs{.mass = true, .impact = true});
  CHECK_THAT(refusal(c, {1.0}), Contains("solver: estimated work") && Contains("set by solver.dt"));
  io::Case fine = c;
  fine.solver.dt = 1e-7;
  CHECK(refusal(fine, {1.0}).empty());
}

TEST_CASE("a fit's evaluations x data above the limit is refused naming the budget", "[budget]") {
  io::Target t;
  t.restitution.resize(1000);
  CHECK_NOTHROW(io::budget::check_fit(t, 100000, true));  // 1e8 collisions: at the limit
  CHECK_THROWS_WITH(io::budget::check_fit(t, 200000, true),
                    Contains("optimizer.max_evaluations: estimated work 2e+08 collisions") &&
                        Contains("optimizer.max_evaluations (or --max-evaluations)"));
  t.c = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 1e5}, {"phase", "average"}, {"phases", 64}});
  t.restitution.resize(12);
  CHECK_THROWS_WITH(io::budget::check_fit(t, 4000, false),
                    Contains("dem: estimated work") && Contains("the default budget") && Contains("64 dem.phases"));
}

TEST_CASE("a long dem sweep is estimated by its replays' own steps, not refused by the stuck bound", "[budget]") {
  // 1e5 log-spaced velocities over [0.01, 3] m/s at t_c/50: the bound "every sticking pair runs
  // 100 t_c" gives 2.8e8 steps (above the 2e8 limit), but the replay stops where it is captured
  // (engine/replay.hpp), and the whole sweep takes 0.4 s. The refined estimate replays 1024 of
  // the velocities: it must be within a factor 2 of the steps all the replays take.
  const io::Case c = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 50}});
  std::vector<double> v(100000);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.01 * std::pow(300.0, double(i) / double(v.size() - 1));
  double taken = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) taken += double(engine::replay_result(io::replay_setup(c, v[i])).steps);
  const double estimate = io::budget::fixed_steps(c, v);
  INFO("estimate " << estimate << " steps, the replays took " << taken);
  CHECK(estimate > 0.5 * taken);
  CHECK(estimate < 2.0 * taken);
  CHECK(refusal(c, v).empty());
}

TEST_CASE("a fit's case with k1 free and an impact block is left to the fit's budget", "[budget]") {
  // A TARGET's case may carry `impact` (the friction fit's angle, a user's habit) while k1 is
  // free: check_case then has no k1 to estimate with and once refused with "nan steps".
  io::Case c = dem_case({{"code", "liggghts-luding"}, {"steps_per_period", 50}});
  c.law.k1 = NAN;
  CHECK(refusal(c, {1.0}).empty());
  c.law.k1 = 1000.0;  // the same case with k1 known is still estimated (and far inside the limit)
  CHECK(refusal(c, {1.0}).empty());
}
