// The worked fitting examples of cases/ end to end: SPEC → TARGET (synth) → fit, noise-free
// recovery, the checked-in TARGET files are what their SPEC generates, the result JSON.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli/cmd_fit.hpp"
#include "cli/cmd_synth.hpp"
#include "cli/fit_report.hpp"
#include "io/case.hpp"
#include "io/error.hpp"
#include "io/target.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
const char* kExamples[] = {"fit-sticking-window", "fit-beyond-delta-star", "fit-noisy"};
std::string case_file(const std::string& name) { return std::string(LUDINGCAL_CASES_DIR) + "/" + name; }

double max_truth_error(const io::Target& t, const fit::FitResult& r) {
  double w = 0;
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const double truth = t.truth.at(fit::param_symbol(r.params[i])).get<double>();
    w = std::max(w, std::fabs(r.values[i] - truth) / std::fabs(truth));
  }
  return w;
}
}  // namespace

TEST_CASE("worked examples: noise-free synthetic data are recovered to 1e-6", "[fit_cli]") {
  for (const char* name : kExamples) {
    SECTION(name) {
      const json spec = io::read_json_file(case_file(std::string(name) + ".synth.json"));
      const io::Target t = io::parse_target(cli::synthesize(spec, false));  // --noise off
      const auto t0 = std::chrono::steady_clock::now();
      const fit::FitResult r = fit::fit(cli::build_problem(t), cli::fit_options(t.optimizer));
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      WARN(name << ": " << r.evaluations << " evaluations, " << s << " s");
      CHECK(r.converged);
      CHECK(max_truth_error(t, r) <= 1e-6);
      CHECK(r.methods == std::vector<std::string>{"exact"});
    }
  }
}

TEST_CASE("checked-in TARGET files are exactly what `ludingcal synth` makes of their SPEC", "[fit_cli]") {
  // Regenerate: ludingcal synth cases/NAME.synth.json -o cases/NAME.json (never hand-edit).
  for (const char* name : kExamples) {
    INFO(name);
    const json spec = io::read_json_file(case_file(std::string(name) + ".synth.json"));
    json expected = cli::synthesize(spec);
    json actual = io::read_json_file(case_file(std::string(name) + ".json"));
    expected["synthetic"].erase("generator");  // the version string may move on
    actual["synthetic"].erase("generator");
    CHECK(actual == expected);
  }
}

TEST_CASE("the noisy example: truth within the reported 2 sigma, result fields of interface.md", "[fit_cli]") {
  const io::Target t = io::load_target(case_file("fit-noisy.json"));
  const fit::FitResult r = fit::fit(cli::build_problem(t), cli::fit_options(t.optimizer));
  const json j = cli::fit_json(t, r, 4000, 1);
  for (const char* k : {"parameters", "manual", "converged", "objective", "evaluations", "residuals", "uncertainty",
                        "warnings", "derived", "optimizer", "method", "truth"})
    CHECK(j.contains(k));
  CHECK(j["residuals"].size() == 12 + 4 + 3);
  CHECK(j["residuals"][0]["target"] == "restitution");
  CHECK(j["residuals"][0].contains("measured"));
  CHECK(j["residuals"][0].contains("model"));
  CHECK(j["uncertainty"]["correlation"].size() == 4);
  CHECK(j["manual"]["coefficientMaxElasticStiffness"] == r.law.kp / r.law.k1);
  CHECK(j["derived"]["dem_time_step"] == M_PI * std::sqrt(t.c.pair.m_eff / r.law.kp) / 50);
  int inside = 0;
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const double truth = t.truth.at(fit::param_symbol(r.params[i])).get<double>();
    inside += std::fabs(r.values[i] - truth) <= 2 * r.uncertainty.std[i];
  }
  CHECK(inside >= 3);  // 2σ each: all four expected in ~83 % of data sets
  CHECK(r.converged);
}

TEST_CASE("benchmark: 4 parameters, 12 restitution + 4 pull-off targets in under 1 s", "[fit_cli][benchmark]") {
  const io::Target t = io::load_target(case_file("fit-sticking-window.json"));
  REQUIRE(t.restitution.size() == 12);
  REQUIRE(t.pull_off.size() == 4);
  const auto t0 = std::chrono::steady_clock::now();
  const fit::FitResult r = fit::fit(cli::build_problem(t), cli::fit_options(t.optimizer));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("fit-sticking-window: " << r.evaluations << " evaluations + " << r.uncertainty.evaluations
                                << " for the Jacobian, " << s << " s wall");
  CHECK(s < 1.0);
}
