// The worked fitting examples of cases/ end to end: SPEC → TARGET (synth) → fit, noise-free
// recovery, the checked-in TARGET files are what their SPEC generates, the result JSON.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/fit_problem.hpp"
#include "io/fit_result.hpp"
#include "app/synth.hpp"

#include "io/case.hpp"
#include "io/error.hpp"
#include "io/target.hpp"
#include "model/stiffness.hpp"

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
      const io::Target t = io::parse_target(app::synthesize(spec, false));  // --noise off
      const auto t0 = std::chrono::steady_clock::now();
      const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      WARN(name << ": " << r.evaluations << " evaluations, " << s << " s");
      CHECK(r.converged);
      CHECK(max_truth_error(t, r) <= 1e-6);
      CHECK(r.methods == std::vector<std::string>{"exact"});
    }
  }
}

TEST_CASE("f0 free and damping that follows k1: noise-free data recovered", "[fit_cli]") {
  // Two 1 mm spheres; truth k1 = 1000, kp/k1 = 5, kc/k1 = 0.5, φf = 0.05. (a) f0 = −2 mN free,
  // with the non-contact zone of cdf = 1.01 (eq. 8); (b) coefficientRestitution = 0.8 fixed:
  // γ_n follows the fitted k1 through eq. (10), kp stays a ratio to k1.
  json spec = json::parse(R"({"case": {"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}],
      "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5, "coefficientAdhesionStiffness": 0.5,
                  "coefficientPlasticityDepth": 0.05, "pullOffForce": -2e-3, "contact_distance_factor": 1.01}},
    "free": {"k1": [100, 1e5], "kp": [1.01e2, 1e7], "kc": [0, 1e5], "phi_f": [1e-4, 0.5], "f0": [-0.01, 0]},
    "optimizer": {"max_evaluations": 6000},
    "synth": {"seed": 3, "restitution": {"velocities": {"from": 0.05, "to": 3, "count": 14}, "sigma": 0.005},
              "pull_off": {"preload_forces": [0.005, 0.02, 0.05, 0.1], "relative_sigma": 0.01}}})");
  SECTION("f0") {
    const io::Target t = io::parse_target(app::synthesize(spec, false));
    const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
    CHECK(r.params.size() == 5);
    CHECK(max_truth_error(t, r) <= 1e-6);
  }
  SECTION("damping") {
    spec["case"]["contact"].erase("pullOffForce");
    spec["case"]["contact"]["coefficientRestitution"] = 0.8;
    spec["free"].erase("f0");
    spec["free"].erase("kp");  // kp = 5 k1 follows the fitted k1
    const io::Target t = io::parse_target(app::synthesize(spec, false));
    REQUIRE(t.kp_ratio == 5);
    REQUIRE(t.restitution_coefficient == 0.8);
    const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
    CHECK(max_truth_error(t, r) <= 1e-6);
    CHECK(r.law.kp == 5 * r.law.k1);
  }
}

TEST_CASE("checked-in TARGET files are exactly what `ludingcal synth` makes of their SPEC", "[fit_cli]") {
  // Regenerate: ludingcal synth cases/NAME.synth.json -o cases/NAME.json (never hand-edit).
  for (const char* name : kExamples) {
    INFO(name);
    const json spec = io::read_json_file(case_file(std::string(name) + ".synth.json"));
    json expected = app::synthesize(spec);
    json actual = io::read_json_file(case_file(std::string(name) + ".json"));
    expected["synthetic"].erase("generator");  // the version string may move on
    actual["synthetic"].erase("generator");
    CHECK(actual == expected);
  }
}

TEST_CASE("the noisy example: truth within the reported 2 sigma, result fields of docs/fit.md", "[fit_cli]") {
  const io::Target t = io::load_target(case_file("fit-noisy.json"));
  const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
  const json j = io::fit_json(t, r, 4000, 1);
  // The configuration echoes the fitted case, not the placeholders the fit started from.
  // (e is not a law field: the echo carries gamma_n, from which eq. (10) gives e.)
  for (const auto& [symbol, value] : j.at("parameters").items())
    if (symbol != "e") CHECK(j.at("configuration").at("contact").at(symbol) == value);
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
  const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("fit-sticking-window: " << r.evaluations << " evaluations + " << r.uncertainty.evaluations
                               << " for the Jacobian, " << s << " s wall");
  CHECK(s < 1.0);
}

TEST_CASE("robustness study on the engine: worked examples x seeds x pipelines", "[.study]") {
  // Success: the objective within 1e-6 (relative) + 1e-9 of a local polish started at the truth.
  const char* env = std::getenv("ALGS");
  std::vector<std::string> algs;
  std::stringstream in(env ? env
                           : "crs2+bobyqa,direct_l+bobyqa,mlsl_lds+bobyqa,isres+bobyqa,direct_l+neldermead+bobyqa,crs2+"
                             "sbplx,crs2+neldermead+bobyqa");
  for (std::string a; std::getline(in, a, ',');) algs.push_back(a);
  const int seeds = std::getenv("SEEDS") ? std::atoi(std::getenv("SEEDS")) : 10;
  const long budget = std::getenv("BUDGET") ? std::atol(std::getenv("BUDGET")) : 4000;
  for (const char* name : kExamples)
    for (bool noise : {false, true}) {
      const json spec = io::read_json_file(case_file(std::string(name) + ".synth.json"));
      std::vector<io::Target> data;
      for (int s = 1; s <= seeds; ++s) data.push_back(io::parse_target(app::synthesize(spec, noise, 100 + s)));
      std::vector<double> ref;
      for (const auto& t : data) {
        fit::Problem p = io::build_problem(t);
        for (auto& f : p.free) f.start = t.truth.at(fit::param_symbol(f.param)).get<double>();
        fit::FitOptions o;
        o.optimizer.algorithm = "bobyqa";
        ref.push_back(fit::fit(p, o).objective);
      }
      // Best known per data set: over the reference and every pipeline (noisy data have several
      // nearby minima at the sticking kinks); success = within Δχ² ≤ 0.01 of it.
      std::vector<std::vector<double>> obj(algs.size(), std::vector<double>(seeds));
      std::vector<long> evals(algs.size(), 0);
      std::vector<double> secs(algs.size(), 0.0);
      for (std::size_t a = 0; a < algs.size(); ++a)
        for (int s = 0; s < seeds; ++s) {
          fit::FitOptions o = io::fit_options(data[s].optimizer);
          o.optimizer.algorithm = algs[a];
          o.optimizer.max_evaluations = budget;
          o.optimizer.seed = static_cast<unsigned>(s + 1);
          if (std::getenv("FRACTION")) o.optimizer.global_fraction = std::atof(std::getenv("FRACTION"));
          if (std::getenv("POP")) o.optimizer.population_per_dim = std::atoi(std::getenv("POP"));
          const auto t0 = std::chrono::steady_clock::now();
          const fit::FitResult r = fit::fit(io::build_problem(data[s]), o);
          secs[a] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          obj[a][s] = r.objective;
          evals[a] += r.evaluations;
          ref[s] = std::min(ref[s], r.objective);
        }
      for (std::size_t a = 0; a < algs.size(); ++a) {
        int ok = 0;
        std::string gaps;
        for (int s = 0; s < seeds; ++s) {
          ok += obj[a][s] <= ref[s] + 0.01;
          if (obj[a][s] > ref[s] + 0.01)
            gaps += " " + std::to_string(s + 1) + ":+" + std::to_string(obj[a][s] - ref[s]);
        }
        const std::string& alg = algs[a];
        const double ms = 1e3 * secs[a] / seeds;
        const double mean_evals = evals[a] / double(seeds);
        std::printf("%-22s noise %-3s %-28s ok %2d/%d  mean evals %5.0f  mean ms %6.1f  misses (seed:+chi2)%s\n", name,
                    noise ? "on" : "off", alg.c_str(), ok, seeds, mean_evals, ms, gaps.c_str());
      }
    }
}

TEST_CASE("stage detail of one engine fit", "[.detail]") {
  const std::string name = std::getenv("CASE") ? std::getenv("CASE") : "fit-noisy";
  const int s = std::getenv("SEED") ? std::atoi(std::getenv("SEED")) : 1;
  const bool noise = !std::getenv("NOISE_OFF");
  const json spec = io::read_json_file(case_file(name + ".synth.json"));
  const io::Target t = io::parse_target(app::synthesize(spec, noise, 100 + s));
  fit::FitOptions o = io::fit_options(t.optimizer);
  if (std::getenv("ALG")) o.optimizer.algorithm = std::getenv("ALG");
  o.optimizer.seed = static_cast<unsigned>(s);
  const fit::FitResult r = fit::fit(io::build_problem(t), o);
  std::printf("objective %.10g converged %d\n", r.objective, r.converged);
  for (const auto& st : r.optimizer.stages)
    std::printf("  %-6s %-14s %-12s evals %5ld  status %-16s f %.6e\n", st.role.c_str(), st.algorithm.c_str(),
                st.origin.c_str(), st.evaluations, st.status.c_str(), st.objective);
  fit::Problem p = io::build_problem(t);
  for (auto& f : p.free) f.start = t.truth.at(fit::param_symbol(f.param)).get<double>();
  o.optimizer.algorithm = "bobyqa";
  const fit::FitResult ref = fit::fit(p, o);
  std::printf("reference from truth: %.10g\n", ref.objective);
  for (std::size_t i = 0; i < r.values.size(); ++i) std::printf("  %g vs ref %g\n", r.values[i], ref.values[i]);
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
}

TEST_CASE("2 sigma coverage on the engine, worked examples re-synthesised with other seeds", "[.coverage]") {
  const int reps = std::getenv("REPS") ? std::atoi(std::getenv("REPS")) : 50;
  for (const char* name : kExamples) {
    const json spec = io::read_json_file(case_file(std::string(name) + ".synth.json"));
    int in1 = 0, in2 = 0, all2 = 0, n = 0;
    for (int s = 1; s <= reps; ++s) {
      const io::Target t = io::parse_target(app::synthesize(spec, true, 5000 + s));
      const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
      bool every = true;
      for (std::size_t i = 0; i < r.params.size(); ++i) {
        const double d = std::fabs(r.values[i] - t.truth.at(fit::param_symbol(r.params[i])).get<double>());
        in1 += d <= r.uncertainty.std[i];
        in2 += d <= 2 * r.uncertainty.std[i];
        every &= d <= 2 * r.uncertainty.std[i];
        ++n;
      }
      all2 += every;
    }
    std::printf("%-22s %d replicates: 1 sigma %.3f, 2 sigma %.3f (per parameter); all four within 2 sigma %.3f\n", name,
                reps, in1 / double(n), in2 / double(n), all2 / double(reps));
  }
}

TEST_CASE("recovery study: fits that ended in a wrong basin reach chi^2 at or below the truth's", "[fit_cli]") {
  // Truths 10 and 28 of tools/bench/fit_study.py (its spec(seed), six free parameters, 12 + 4 + 4
  // noisy data). With the 9000-evaluation default budget alone they ended at χ² = 5262 and 36.3
  // (χ² at the truth: 18.9 and 11.7, docs/fit.md "Recovery study"); independent global rounds
  // (other seeds) and the budget extension go on until the χ² is plausible and two minima agree. χ² at the truth = Σ ((exact − measured)/σ)²,
  // exact from the same SPEC with the noise off.
  const char* contact[] = {
      R"({"elasticStiffness": 1863.6853829961333, "coefficientMaxElasticStiffness": 3.988509034014778,
          "coefficientAdhesionStiffness": 0.09570136271910724, "coefficientPlasticityDepth": 0.03214609529451144,
          "coefficientRestitution": 0.8846624379750619, "pullOffForce": -0.001332351662577067})",
      R"({"elasticStiffness": 648.525675181034, "coefficientMaxElasticStiffness": 2.4688331223138227,
          "coefficientAdhesionStiffness": 0.10080064430136726, "coefficientPlasticityDepth": 0.03013529305540679,
          "coefficientRestitution": 0.6463738517707365, "pullOffForce": -0.0005822755465858927})"};
  const int seeds[] = {10, 28};
  for (int k = 0; k < 2; ++k) {
    json spec =
        json::parse(R"({"case": {"bodies": [{"radius": 0.001, "density": 2000}, {"radius": 0.001, "density": 2000}]},
        "free": {"k1": [100, 1e5], "kp": [101, 1e7], "kc": [0, 1e5], "phi_f": [1e-4, 0.5], "e": [0.3, 1.0], "f0": [-0.01, 0]},
        "optimizer": {"seed": 1},
        "synth": {"noise": "on", "restitution": {"velocities": {"from": 0.05, "to": 3.0, "count": 12, "spacing": "log"}, "sigma": 0.01},
                  "pull_off": {"preload_forces": [0.01, 0.03, 0.1, 0.3], "relative_sigma": 0.02},
                  "contact_time": {"velocities": [0.05, 0.1, 0.2, 0.4], "relative_sigma": 0.01}}})");
    spec["case"]["contact"] = json::parse(contact[k]);
    spec["case"]["contact"]["contact_distance_factor"] = 1.0;
    spec["synth"]["seed"] = seeds[k];
    const json noisy = app::synthesize(spec), exact = app::synthesize(spec, false);
    double chi2_truth = 0.0;
    for (const auto& [target, list] : noisy.at("targets").items())
      for (std::size_t i = 0; i < list.size(); ++i) {
        const double d =
            exact.at("targets").at(target).at(i).at("value").get<double>() - list[i].at("value").get<double>();
        chi2_truth += std::pow(d / list[i].at("sigma").get<double>(), 2);
      }
    const io::Target t = io::parse_target(noisy);
    const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
    INFO("truth " << seeds[k] << ": chi2 " << r.objective << " at the fit, " << chi2_truth << " at the truth");
    CHECK((r.optimizer.extended || r.optimizer.global_rounds > 1));
    CHECK(r.optimizer.max_evaluations % 9000 == 0);  // rounds and extension in units of 250 n², n = 6
    CHECK(r.objective <= chi2_truth);
    CHECK(max_truth_error(t, r) <= 0.1);
  }
}

// A poor pull-off fit through a DEM code without f0 (yade) must not advise "free f0", which that
// code refuses (free.f0: exit 2); the continuum fit of the same data does advise it. The data
// fall with the preload, which eq. (5) cannot follow with any kc (its pull-off grows with it).
TEST_CASE("fit/advice: no free-f0 advice for a DEM code without f0", "[fit][dem]") {
  json spec = json::parse(R"({"case": {"bodies": [{"radius": 0.001, "density": 2500}, {"radius": 0.001, "density": 2500}],
      "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                  "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.1}},
      "free": {"kc": [1, 1e4]}, "optimizer": {"max_evaluations": 200, "seed": 1},
      "targets": {"pull_off": [{"preload_force": 1e-4, "value": -2e-5, "sigma": 1e-7},
                               {"preload_force": 1e-3, "value": -1e-6, "sigma": 1e-7},
                               {"preload_force": 1e-2, "value": -1e-7, "sigma": 1e-8}]}})");
  auto advised_f0 = [](const json& target) {
    const io::Target t = io::parse_target(target);
    const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
    bool poor = false, f0 = false;
    for (const auto& w : r.warnings) {
      poor = poor || w.find("poor fit") != std::string::npos;
      f0 = f0 || w.find("free f0") != std::string::npos;
    }
    CHECK(poor);
    return f0;
  };
  CHECK(advised_f0(spec));
  spec["case"]["dem"] = json::parse(R"({"code": "yade", "steps_per_period": 50})");
  CHECK_FALSE(advised_f0(spec));
}

TEST_CASE("the shipped example (tools/example.sh): material-derived k1, no warning, truth within 2 sigma",
          "[fit_cli]") {
  // Regenerate: ludingcal synth cases/fit-example.synth.json -o cases/fit-example.json.
  const json spec = io::read_json_file(case_file("fit-example.synth.json"));
  json expected = app::synthesize(spec), actual = io::read_json_file(case_file("fit-example.json"));
  expected["synthetic"].erase("generator");
  actual["synthetic"].erase("generator");
  CHECK(actual == expected);
  const io::Target t = io::load_target(case_file("fit-example.json"));
  const fit::FitResult r = fit::fit(io::build_problem(t), io::fit_options(t.optimizer));
  const json j = io::fit_json(t, r, r.optimizer.max_evaluations, 1);
  // k1 of the truth is eq. (1) at V = 1 m/s for the beads (characteristicVelocity): k_H itself.
  const double k_v1 = model::k1_from_characteristic_velocity(t.y_eff, t.c.pair.r_eff, t.c.pair.m_eff, 1.0);
  CHECK(std::fabs(j["truth"]["values"]["k1"].get<double>() / k_v1 - 1.0) < 1e-12);
  for (const auto& w : j["warnings"])  // a search note may appear; nothing about the parameters
    CHECK_THAT(w.get<std::string>(), !Contains("implausible") && !Contains("far from Hertz") &&
                                         !Contains("on bound") && !Contains("tiny time step") && !Contains("units"));
  for (const auto& [name, truth] : j["truth"]["values"].items()) {
    if (!j["intervals"].contains(name)) continue;
    const json& iv = j["intervals"][name];
    INFO(name);
    CHECK(truth.get<double>() >= iv["lower_2sigma"].get<double>());
    CHECK(truth.get<double>() <= iv["upper_2sigma"].get<double>());
  }
}
