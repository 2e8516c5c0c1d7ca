// Damping as a fitted parameter (eq. 10 and its inverse), material- and data-derived bounds
// (docs/fit.md "Bounds"), the sanity warnings, and the kind of each interval (docs/fit.md
// "Intervals"), on closed-form forward models: every expected number follows from a formula here.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "fit/damping.hpp"
#include "fit/fit.hpp"
#include "fit/material.hpp"
#include "fit/profile.hpp"

using namespace luding::fit;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

// A linear spring hit at `velocity`: peak overlap v √(m/k1) (model.md §4), "measured" = k1.
class LinearSpring : public Residual {
 public:
  LinearSpring(int i, double velocity, double value, double sigma, double m)
      : Residual(Datum{Quantity::restitution, i, value, sigma, Abscissa::velocity, velocity}), m_(m) {}
  double model(const luding::model::LawParams& p) const override { return p.k1; }
  double peak_overlap(const luding::model::LawParams& p) const override {
    return datum().abscissa * std::sqrt(m_ / p.k1);
  }

 private:
  double m_;
};

Problem spring_problem(double m, double r, std::vector<double> velocities) {
  Problem p;
  p.base.k1 = 1.0;
  p.base.kp = 1e12;
  p.base.phi_f = 0.1;
  p.m_eff = m;
  p.material.r_eff = r;
  FreeParameter k1;
  k1.param = Param::k1;
  p.free.push_back(k1);  // no bounds: derived
  for (std::size_t i = 0; i < velocities.size(); ++i)
    p.residuals.push_back(std::make_shared<LinearSpring>(int(i), velocities[i], 1.0, 1.0, m));
  return p;
}

}  // namespace

TEST_CASE("eq. (10) and its inverse: a free e maps to gamma_n and back", "[material]") {
  const double m = 1e-5, k1 = 3e6;
  for (double e : {0.05, 0.3, 0.82, 0.999}) {
    const double g = luding::model::gamma_from_restitution(e, m, k1);
    CHECK_THAT(restitution_from_gamma(g, m, k1), WithinRel(e, 1e-12));
  }
  CHECK(restitution_from_gamma(0.0, m, k1) == 1.0);
  CHECK(restitution_from_gamma(2.0 * std::sqrt(m * k1), m, k1) == 0.0);  // critical damping
}

TEST_CASE("default k1 bounds: overlap at the highest velocity between 1e-6 R and 0.1 R", "[material]") {
  const double m = 1e-5, r = 1e-3, v = 10.0;
  const Problem p = resolve_bounds(spring_problem(m, r, {0.1, 1.0, v}));
  // δ = v √(m/k1) ⇒ k1 = m v² / δ²
  CHECK_THAT(p.free[0].lo, WithinRel(m * v * v / std::pow(0.1 * r, 2), 1e-12));
  CHECK_THAT(p.free[0].hi, WithinRel(m * v * v / std::pow(1e-6 * r, 2), 1e-12));
}

TEST_CASE("hertz_factor bounds k1 around eq. (1); the prior is one more datum", "[material]") {
  Problem p = spring_problem(1.047e-5, 1e-3, {0.1, 10.0});
  p.material.y_eff = 6.0e10;
  p.material.k1_hertz_factor = 10.0;
  p.material.k1_hertz_prior = 3.0;
  // eq. (1) written out: k1 = (16/15) Y* √R* (15 m* V² / (16 Y* √R*))^(1/5), V = 10 m/s
  const double a = 6.0e10 * std::sqrt(1e-3);
  const double kh = 16.0 / 15.0 * a * std::pow(15.0 * 1.047e-5 * 100.0 / (16.0 * a), 0.2);
  const Problem q = resolve_bounds(p);
  CHECK_THAT(q.free[0].lo, WithinRel(kh / 10.0, 1e-12));
  CHECK_THAT(q.free[0].hi, WithinRel(kh * 10.0, 1e-12));
  REQUIRE(q.residuals.size() == 3);
  CHECK(q.residuals.back()->datum().target == Quantity::prior);
  CHECK_THAT(q.residuals.back()->datum().sigma, WithinRel(std::log(3.0), 1e-12));
  p.material.y_eff = NAN;
  CHECK_THROWS_WITH(resolve_bounds(p), Contains("free.k1") && Contains("youngsModulus"));
}

TEST_CASE("sanity: a soft k1 reaching 29 % of R is flagged with what to do", "[material]") {
  const double m = 1e-5, r = 1e-3, v = 10.0;
  Problem p = spring_problem(m, r, {v});
  luding::model::LawParams law = p.base;
  law.k1 = m * v * v / std::pow(0.29 * r, 2);  // overlap 0.29 R at 10 m/s
  const auto w = sanity_warnings(p, law, 1e-6);
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Contains("max overlap/R* = 0.29") && Contains("hertz_factor"));
  law.k1 = m * v * v / std::pow(0.01 * r, 2);  // 1 %: plausible
  CHECK(sanity_warnings(p, law, 1e-6).empty());
  CHECK_THAT(sanity_warnings(p, law, 1e-10)[0], Contains("time step") && Contains("free.kp"));
}

namespace {
// y = x, three data 0.05, −0.05, 0 with σ = 0.1: χ²(x) = 0.5 + 300 x², optimum x = 0 on its bound.
class Identity : public Residual {
 public:
  Identity(int i, double y) : Residual(Datum{Quantity::pull_off, i, y, 0.1, Abscissa::preload_force, 1.0 + i}) {}
  double model(const luding::model::LawParams& p) const override { return -p.f0; }
};
}  // namespace

TEST_CASE("a parameter on its bound gets a one-sided profile interval", "[material][profile]") {
  Problem p;
  p.base.k1 = 1.0;
  p.base.kp = 2.0;
  p.base.phi_f = 0.1;
  FreeParameter f0;
  f0.param = Param::f0;
  f0.lo = -1.0;
  f0.hi = 0.0;  // x = −f0 ≥ 0: the optimum x = 0 is the bound f0 = 0
  p.free.push_back(f0);
  for (int i = 0; i < 3; ++i)
    p.residuals.push_back(std::make_shared<Identity>(i, std::vector<double>{0.05, -0.05, 0.0}[i]));
  const FitResult r = fit(p, {});
  REQUIRE(r.profiles.intervals.size() == 1);
  const Interval& iv = r.profiles.intervals[0];
  CHECK(iv.kind == IntervalKind::profile);
  CHECK(iv.reason == "bound");
  CHECK(iv.hi_at_bound);
  // χ²/dof = 0.25 < 1: the intervals are scaled up only (docs/fit.md "Uncertainty"), so s = 1:
  // 1σ where 300 x² = 1, 2σ where 300 x² = 4. (This test expected s = 0.25, the convention before
  // "scaled up only"; it did not run under ctest while test_parameters.cpp had a test named with
  // an unbalanced "]", which made catch_discover_tests join every later test_fit test into one.)
  CHECK_THAT(-iv.lo, WithinRel(std::sqrt(1.0 / 300.0), 1e-3));
  CHECK_THAT(-iv.lo_2sigma, WithinRel(std::sqrt(4.0 / 300.0), 1e-3));
}
