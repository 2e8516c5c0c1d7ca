// The fit core against the closed-form forward model of model.md §4 (tests/fit/closed_form.hpp):
// noise-free data are recovered, noisy data are covered by the reported 2σ.
#include <catch2/catch.hpp>

#include "closed_form.hpp"
#include "fit/fit.hpp"
#include "synthetic.hpp"

using namespace luding::fit;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
bool any_warning(const FitResult& r, const std::string& start) {
  for (const auto& w : r.warnings)
    if (w.rfind(start, 0) == 0) return true;
  return false;
}
}  // namespace

TEST_CASE("closed-form forward model has the sticking window of model.md section 4", "[closed_form]") {
  // k1 = 1000, kp = 5000, kc = 500: sticking iff k2/k1 ≥ 2 + k1/kc = 4, i.e. from
  // v_s1 = v* k1 (k1 + kc)/(kc (kp − k1)) = 0.75 v*; rebound again above
  // v_r2 = v* √[(1 − k1/kp) + kc (kp − k1)²/(k1 kp (kp + kc))] = v* √(0.8 + 8/27.5).
  const auto p = synthetic::sticking_window().truth;
  const double m = closed_form::m_eff();
  const double v_star = luding::model::delta_star(p) * std::sqrt(p.k1 / m);
  CHECK_THAT(closed_form::restitution_sq(p, m, 0.75 * v_star), WithinAbs(0.0, 1e-14));
  CHECK_THAT(closed_form::restitution_sq(p, m, v_star * std::sqrt(0.8 + 8.0 / 27.5)), WithinAbs(0.0, 1e-14));
  CHECK(closed_form::restitution(p, m, 0.7 * v_star) > 0.0);
  CHECK(closed_form::restitution(p, m, 0.9 * v_star) == 0.0);
  CHECK(closed_form::restitution(p, m, 1.1 * v_star) > 0.0);
  // Continuity at v*: both branches give e² = k1/kp − kc (kp − k1)²/(k1 kp (kp + kc)) = 0.2 − 8/27.5 < 0 → 0.
  CHECK(closed_form::restitution(p, m, v_star) == 0.0);
}

TEST_CASE("noise-free data of the worked examples are recovered to 1e-6", "[fit]") {
  for (const auto& ex : {synthetic::sticking_window(), synthetic::beyond_delta_star(), synthetic::moderate()}) {
    SECTION(ex.name) {
      FitOptions o;  // auto, default budget (4000 for 4 parameters: 250 n^2, at least 4000), seed 1
      const FitResult r = fit(synthetic::problem(ex, false), o);
      INFO(ex.name << " evaluations " << r.evaluations);
      CHECK(r.converged);
      CHECK(r.optimizer.max_evaluations == 4000);
      CHECK(r.evaluations <= r.optimizer.max_evaluations);
      CHECK(r.objective < 1e-12);  // exact data: χ² → 0
      for (std::size_t i = 0; i < r.params.size(); ++i)
        CHECK_THAT(r.values[i], WithinRel(get(ex.truth, r.params[i]), 1e-6));
      CHECK_FALSE(any_warning(r, "not identifiable"));
      CHECK_FALSE(any_warning(r, "poor fit"));
      CHECK_FALSE(any_warning(r, "not converged"));
      for (const auto& res : r.residuals)
        CHECK_THAT(res.model, WithinAbs(res.datum.measured, 1e-6 * res.datum.sigma + 1e-300));
    }
  }
}

TEST_CASE("noisy data: the truth lies inside the reported 2 sigma in most replicates", "[fit][noise]") {
  // 6 seeded replicates × 4 parameters of the "moderate" example; nominal 2σ coverage is 95 %.
  // Measured with 100 replicates (docs/fit.md): see the coverage study.
  const auto ex = synthetic::moderate();
  int inside = 0, total = 0;
  for (unsigned long seed = 1; seed <= 6; ++seed) {
    FitOptions o;
    o.optimizer.seed = static_cast<unsigned>(seed);
    const FitResult r = fit(synthetic::problem(ex, true, seed), o);
    REQUIRE(r.converged);
    CHECK(r.uncertainty.scaled == (r.uncertainty.reduced_chi2 > 1.0));  // scaled up only
    for (std::size_t i = 0; i < r.params.size(); ++i) {
      REQUIRE(std::isfinite(r.uncertainty.std[i]));
      inside += std::fabs(r.values[i] - get(ex.truth, r.params[i])) <= 2 * r.uncertainty.std[i];
      ++total;
    }
  }
  INFO("2 sigma coverage " << inside << "/" << total);
  CHECK(inside >= 0.75 * total);
}

TEST_CASE("the same seed gives the same fit", "[fit]") {
  const auto p = synthetic::problem(synthetic::moderate(), true, 7);
  FitOptions o;
  o.optimizer.seed = 3;
  const FitResult a = fit(p, o), b = fit(p, o);
  CHECK(a.values == b.values);
  CHECK(a.evaluations == b.evaluations);
}

TEST_CASE("contradictory and unreachable data give warnings, not a crash", "[fit]") {
  auto p = synthetic::problem(synthetic::beyond_delta_star(), false);
  // Two restitution data at the same velocity 20σ apart, and one above 1 + 3σ.
  const double v = 0.3, m = p.m_eff;
  p.residuals.push_back(std::make_shared<closed_form::Residual>(closed_form::Kind::restitution, m, v, 0.2, 0.01, 12));
  p.residuals.push_back(std::make_shared<closed_form::Residual>(closed_form::Kind::restitution, m, v, 1.2, 0.01, 13));
  FitOptions o;
  o.optimizer.max_evaluations = 1500;
  const FitResult r = fit(p, o);
  CHECK(any_warning(r, "unreachable: targets.restitution[13] value 1.2"));
  CHECK(any_warning(r, "poor fit"));
}
