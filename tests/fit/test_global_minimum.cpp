// "The global minimum, or say so" (docs/fit.md "Optimizer" step 8, "dt-aware fit"): a fit is
// never reported converged above a lower χ² that one of its own starts, basins or profile
// excursions found. The glass beads of cases/fit-glass-beads-liggghts.json (issue 18's story):
// before the multi-fidelity search, seed 1 ended "converged" at χ² = 169.8 (an elastic contact,
// kp/k1 ≈ 1, e flat at 0.82) where seed 3 reached 74.5 and the continuum law's own minimum
// scores 30.3 in the replay.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/fit_problem.hpp"
#include "io/case.hpp"
#include "io/target.hpp"

using namespace luding;
using nlohmann::json;

namespace {
json glass_beads() { return io::read_json_file(std::string(LUDINGCAL_CASES_DIR) + "/fit-glass-beads-liggghts.json"); }

fit::FitResult run(const json& target) {
  const io::Target t = io::parse_target(target);
  return fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
}
}  // namespace

TEST_CASE("glass beads in LIGGGHTS: the replay ends in the continuum's best basin, never converged above a basin",
          "[fit_cli]") {
  const fit::FitResult r = run(glass_beads());
  const auto& s = r.optimizer;
  REQUIRE(s.basins.size() >= 2);  // the continuum basins and the replay's own global stage
  bool replay_global = false;
  for (const auto& b : s.basins) {
    INFO(b.origin << ": continuum " << b.continuum_objective << ", replay " << b.objective);
    CHECK(b.objective >= r.objective - 1e-9 * r.objective);  // the best of them is the one reported
    replay_global |= b.origin == "replay_global";
  }
  CHECK(replay_global);
  CHECK(s.basins.front().origin == "continuum_1");
  // The continuum law's best basin (χ² 30.29 in the continuum, 30.34 in the replay at dt = 1e-7,
  // 16 phases: measured with seeds 1-3, docs/fit.md) against 169.8 before.
  CHECK(r.objective < 30.35);
  CHECK(r.profiles.lower_u.empty());  // no profile excursion below it
  if (r.converged) CHECK(s.not_converged.empty());
}

TEST_CASE("glass beads, continuum law: independent global rounds leave the elastic attractor", "[fit_cli]") {
  // Seed 1's single global stage and all its 33 chains ended at χ² = 183.88 (kp/k1 ≈ 1, e flat at
  // 0.846) and reported converged; seeds 2 and 3 reach 30.29 (k1 = k_H/10, φf on its floor).
  json t = glass_beads();
  t["case"].erase("dem");
  const fit::FitResult r = run(t);
  CHECK(r.optimizer.global_rounds >= 2);
  CHECK(r.objective < 30.3);
  CHECK(r.converged == r.optimizer.not_converged.empty());
}

TEST_CASE("bounded replay work: k1 bounds that need more than 300 steps per contact are narrowed or refused",
          "[fit_cli]") {
  // cases/fit-dem-liggghts.json at dem.dt = 1e-7 s: m* = 5.236e-6 kg, so k1 >= m* (pi/(300 dt))^2
  // = 5.742e4 N/m keeps a contact (at most pi sqrt(m*/k1)) within 300 steps.
  json t = io::read_json_file(std::string(LUDINGCAL_CASES_DIR) + "/fit-dem-liggghts.json");
  t["case"]["dem"]["dt"] = 1e-7;
  t["optimizer"]["max_evaluations"] = 30;  // the narrowing is decided before the search
  const fit::FitResult r = run(t);
  bool stated = false;
  for (const auto& w : r.warnings) stated |= w.rfind("bounded work: free.k1 lower bound raised from 100 to 5.74", 0) == 0;
  CHECK(stated);
  CHECK(r.bounds[0].first == Approx(5.742e4).epsilon(2e-3));  // k1 is the first free parameter
  t["free"]["k1"] = json::array({100, 1000});
  t["free"]["kp"] = json::array({101, 5000});
  CHECK_THROWS_WITH(run(t), Catch::Matchers::Contains("free.k1: every k1 up to 1000 N/m needs more than 300"));
}
