// The friction calibration end to end (docs/fit.md "Friction calibration"): the worked example
// cases/fit-friction.json through io::load_target → build_problem → fit → fit_json, and the
// tangential rows staying out of a head-on fit's result.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"
#include "io/target.hpp"

using namespace luding;
using nlohmann::json;

namespace {
std::string case_file(const std::string& name) { return std::string(LUDINGCAL_CASES_DIR) + "/" + name; }
}  // namespace

TEST_CASE("friction example: mu and k_t/k1 of the data's making within 2 sigma, DEM names in manual",
          "[fit_cli][friction]") {
  // The data were made by the engine at μ = 0.092, k_t/k1 = 2/7 with Gaussian noise (the case's
  // description): one realisation, so the check is the 2σ interval (~95 % per parameter).
  const io::Target t = io::load_target(case_file("fit-friction.json"));
  REQUIRE(t.oblique.size() == 12 + 12 + 4);
  const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
  const json j = io::fit_json(t, r, 0, 1);
  CHECK(r.converged);
  const double truth[] = {0.092, 2.0 / 7.0};
  const char* names[] = {"mu", "kt_k1"};
  for (int k = 0; k < 2; ++k) {
    const json& v = j.at("intervals").at(names[k]);
    INFO(names[k] << " " << v.dump());
    CHECK(v.at("lower_2sigma").get<double>() <= truth[k]);
    CHECK(truth[k] <= v.at("upper_2sigma").get<double>());
  }
  CHECK(j.at("manual").at("coefficientFriction") == r.law.tangential.mu);
  CHECK(j.at("manual").at("coeffFrictionStiffness") == r.law.tangential.kt_ratio);
  CHECK_FALSE(j.at("manual").contains("FrictionViscosity"));  // not fitted: the case's default stays
  CHECK(j.at("parameters").at("gt_gn") == 1.0);
  // The configuration echoes the fitted tangential law, not the case's μ = 0.
  CHECK(j.at("configuration").at("contact").at("coefficientFriction") == r.law.tangential.mu);
  CHECK(j.at("residuals").size() == 28);
  CHECK(j.at("residuals")[0].at("target") == "restitution_tangential");
  CHECK(j.at("residuals")[0].contains("angle_deg"));
  CHECK(j.at("methods").size() == 1);
}

TEST_CASE("a head-on fit's result has no tangential rows", "[fit_cli][friction]") {
  io::Target t = io::load_target(case_file("fit-noisy.json"));
  fit::FitResult r;  // the result's form only: no fit needed
  r.law = t.c.law;
  r.law.k1 = 1000;
  r.law.kp = 5000;
  const json j = io::fit_json(t, r, 0, 1);
  for (const char* k : {"mu", "kt_k1", "gt_gn"}) CHECK_FALSE(j.at("parameters").contains(k));
  for (const char* k : {"coefficientFriction", "coeffFrictionStiffness", "FrictionViscosity"}) {
    CHECK_FALSE(j.at("manual").contains(k));
    CHECK_FALSE(j.at("uncertainty").at("manual_std").contains(k));
  }
}

TEST_CASE("a dt-aware friction fit frees only what the code's replay takes", "[fit_cli][friction]") {
  // engine/replay_oblique_vv.cpp: LIGGGHTS `tangential history` fixes k_t = k1 (a free kt_k1
  // would be silently ignored); tan_luding takes k_t = coeffFrictionStiffness k1 from the scene.
  // Yade shears with G0 = γn: its k_t (ks) is the fit's, its γ_t is not.
  std::ifstream in(case_file("fit-friction.json"));
  const json base = json::parse(in);
  auto with_dem = [&](const json& dem, const json& free) {
    json t = base;
    t["case"]["dem"] = dem;
    t["free"] = free;
    return t;
  };
  const json kt = {{"mu", {0.01, 0.5}}, {"kt_k1", {0.05, 2.0}}};
  CHECK_THROWS_WITH(io::parse_target(with_dem({{"code", "liggghts-luding"}, {"steps_per_period", 50}}, kt)),
                    Catch::Contains("free.kt_k1: the liggghts-luding replay does not take k_t/k1"));
  CHECK_NOTHROW(io::parse_target(
      with_dem({{"code", "liggghts-luding"}, {"steps_per_period", 50}, {"tangential", "tan_luding"}}, kt)));
  CHECK_NOTHROW(io::parse_target(with_dem({{"code", "yade"}, {"steps_per_period", 50}}, kt)));
  CHECK_THROWS_WITH(io::parse_target(with_dem({{"code", "yade"}, {"steps_per_period", 50}},
                                              {{"mu", {0.01, 0.5}}, {"gt_gn", {0.1, 2.0}}})),
                    Catch::Contains("free.gt_gn: the yade replay does not take gamma_t/gamma_n"));
}
