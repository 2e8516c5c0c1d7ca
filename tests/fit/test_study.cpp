// Robustness study of optimizer pipelines (docs/fit.md "Choice of the default"); hidden: run
// with `test_fit "[.study]"` (env: ALGS="a,b", BUDGETS="1000,4000", CASES=20, STARTS, FRACTION).
// Cases: the three worked examples, then random truths (seeded) with data placed around v*.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "fit/fit.hpp"
#include "synthetic.hpp"

using namespace luding::fit;

namespace {
double worst_rel_error(const FitResult& r, const luding::model::LawParams& truth) {
  double w = 0.0;
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const double t = get(truth, r.params[i]);
    w = std::max(w, std::fabs(r.values[i] - t) / std::fabs(t));
  }
  return w;
}

std::vector<std::string> split(const char* env, const char* fallback) {
  std::stringstream in(std::getenv(env) ? std::getenv(env) : fallback);
  std::vector<std::string> out;
  for (std::string t; std::getline(in, t, ',');) out.push_back(t);
  return out;
}

// Random truth: k1 ∈ [300, 3e4], kp/k1 ∈ [1.5, 20], kc/k1 ∈ [0.02, 2], φf ∈ [0.005, 0.2]
// (log-uniform); 12 velocities over [0.05, 3] v*, 4 preloads over [0.1, 2] k1 δ*.
synthetic::Example random_example(unsigned long seed) {
  std::mt19937_64 g(seed);
  auto logu = [&](double a, double b) {
    return a * std::pow(b / a, (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53);
  };
  const double k1 = logu(300, 3e4);
  auto t = closed_form::truth(k1, k1 * logu(1.5, 20), k1 * logu(0.02, 2), logu(0.005, 0.2));
  const double v_star = luding::model::delta_star(t) * std::sqrt(t.k1 / closed_form::m_eff());
  const double f_star = t.k1 * luding::model::delta_star(t);
  synthetic::Example ex{"random_" + std::to_string(seed),
                        t,
                        synthetic::log_spaced(0.05 * v_star, 3 * v_star, 12),
                        synthetic::log_spaced(0.1 * f_star, 2 * f_star, 4),
                        {}};
  return ex;
}
}  // namespace

TEST_CASE("optimizer robustness study", "[.study]") {
  const auto pipelines = split("ALGS", "direct_l+bobyqa,crs2+bobyqa,mlsl_lds+bobyqa,direct_l+neldermead+bobyqa");
  const auto budgets = split("BUDGETS", "1000,2000,4000");
  const int cases = std::getenv("CASES") ? std::atoi(std::getenv("CASES")) : 20;
  std::vector<synthetic::Example> examples = {synthetic::sticking_window(), synthetic::beyond_delta_star(),
                                              synthetic::moderate()};
  for (int i = 0; i < cases; ++i) examples.push_back(random_example(100 + i));
  for (const auto& b : budgets)
    for (const auto& alg : pipelines) {
      int ok = 0, conv = 0, n = 0;
      long evals = 0;
      double secs = 0;
      std::string failed;
      for (const auto& ex : examples) {
        FitOptions o;
        o.optimizer.algorithm = alg;
        o.optimizer.max_evaluations = std::atol(b.c_str());
        if (std::getenv("STARTS")) o.optimizer.starts = std::atoi(std::getenv("STARTS"));
        if (std::getenv("FRACTION")) o.optimizer.global_fraction = std::atof(std::getenv("FRACTION"));
        if (std::getenv("POP")) o.optimizer.population_per_dim = std::atoi(std::getenv("POP"));
        const auto t0 = std::chrono::steady_clock::now();
        const FitResult r = fit(synthetic::problem(ex, false), o);
        secs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const bool good = worst_rel_error(r, ex.truth) <= 1e-6;
        ok += good;
        conv += r.converged;
        evals += r.evaluations;
        ++n;
        if (!good) failed += " " + ex.name.substr(0, 6) + (ex.name.size() > 7 ? ex.name.substr(7) : "");
      }
      std::printf("%5s %-30s recovered %2d/%d converged %2d  mean evals %5.0f  ms %.1f  failed:%s\n", b.c_str(),
                  alg.c_str(), ok, n, conv, evals / double(n), 1e3 * secs / n, failed.c_str());
    }
}

TEST_CASE("optimizer stage detail", "[.detail]") {
  const char* alg = std::getenv("ALG") ? std::getenv("ALG") : "auto";
  const long budget = std::getenv("BUDGET") ? std::atol(std::getenv("BUDGET")) : 4000;
  std::vector<synthetic::Example> examples = {synthetic::sticking_window(), synthetic::beyond_delta_star(),
                                              synthetic::moderate()};
  if (std::getenv("RANDOM")) examples = {random_example(std::atol(std::getenv("RANDOM")))};
  for (const auto& ex : examples) {
    FitOptions o;
    o.optimizer.algorithm = alg;
    o.optimizer.max_evaluations = budget;
    const FitResult r = fit(synthetic::problem(ex, false), o);
    std::printf("%s: worst rel %.2e converged %d\n", ex.name.c_str(), worst_rel_error(r, ex.truth), r.converged);
    for (const auto& s : r.optimizer.stages)
      std::printf("  %-6s %-14s %-12s evals %5ld  status %-16s f %.3e\n", s.role.c_str(), s.algorithm.c_str(),
                  s.origin.c_str(), s.evaluations, s.status.c_str(), s.objective);
    for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  }
}

TEST_CASE("2 sigma coverage study", "[.coverage]") {
  const int reps = std::getenv("REPS") ? std::atoi(std::getenv("REPS")) : 100;
  for (const auto& ex : {synthetic::sticking_window(), synthetic::beyond_delta_star(), synthetic::moderate()}) {
    std::vector<int> in1(4, 0), in2(4, 0);
    int n = 0, conv = 0;
    double chi = 0;
    for (int s = 1; s <= reps; ++s) {
      FitOptions o;
      o.optimizer.seed = static_cast<unsigned>(s);
      const FitResult r = fit(synthetic::problem(ex, true, 1000 + s), o);
      conv += r.converged;
      chi += r.uncertainty.reduced_chi2;
      ++n;
      for (std::size_t i = 0; i < r.params.size(); ++i) {
        const double d = std::fabs(r.values[i] - get(ex.truth, r.params[i]));
        in1[i] += d <= r.uncertainty.std[i];
        in2[i] += d <= 2 * r.uncertainty.std[i];
      }
    }
    std::printf(
        "%-18s reps %d converged %d mean reduced chi2 %.3f | 1sigma k1 %.2f kp %.2f kc %.2f phi %.2f | 2sigma k1 %.2f "
        "kp %.2f kc %.2f phi %.2f\n",
        ex.name.c_str(), n, conv, chi / n, in1[0] / double(n), in1[1] / double(n), in1[2] / double(n),
        in1[3] / double(n), in2[0] / double(n), in2[1] / double(n), in2[2] / double(n), in2[3] / double(n));
  }
}
