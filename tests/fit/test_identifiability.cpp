// Uncertainty and identifiability (src/fit/uncertainty.hpp, diagnostics.hpp) on the closed-form
// forward model: model.md §4 makes e depend on (k1, kp, kc, φf) only through kp/k1, kc/k1 and
// v* ∝ φf √k1 (δ* = kp/(kp − k1) φf a12, v* = δ* √(k1/m*)), so restitution alone leaves the
// direction k1, kp, kc ∝ s, φf ∝ s^−1/2 free.
#include <catch2/catch.hpp>

#include "closed_form.hpp"
#include "fit/fit.hpp"
#include "synthetic.hpp"

using namespace luding::fit;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
std::string warning(const FitResult& r, const std::string& start) {
  for (const auto& w : r.warnings)
    if (w.rfind(start, 0) == 0) return w;
  return "";
}
Problem restitution_only(synthetic::Example ex, std::vector<FreeParameter> free = synthetic::default_free()) {
  ex.preloads.clear();
  return synthetic::problem(ex, false, 1, std::move(free));
}
}  // namespace

TEST_CASE("restitution alone: k1, kp, kc, phi_f are not identifiable, and it says which combination",
          "[identifiability]") {
  const auto ex = synthetic::sticking_window();
  const Problem p = restitution_only(ex);
  Evaluator e(p);
  std::vector<double> u;
  for (std::size_t i = 0; i < e.size(); ++i) u.push_back(e.coordinates()[i].to_unit(get(ex.truth, p.free[i].param)));
  const Uncertainty unc = analyse(e, u);
  REQUIRE(unc.degeneracies.size() == 1);
  const auto& w = unc.degeneracies[0].direction;  // order k1, kp, kc, phi_f
  CHECK_THAT(w[0], WithinAbs(1.0, 1e-4));
  CHECK_THAT(w[1], WithinAbs(1.0, 1e-4));
  CHECK_THAT(w[2], WithinAbs(1.0, 1e-4));
  CHECK_THAT(w[3], WithinAbs(-0.5, 1e-4));
  for (double s : unc.std) CHECK(std::isnan(s));
  CHECK(determined_combinations(unc.degeneracies[0], {Param::k1, Param::kp, Param::kc, Param::phi_f}, e.physical(u)) ==
        "kp/k1, kc/k1, phi_f*sqrt(k1)");

  FitOptions o;
  o.optimizer.max_evaluations = 2000;
  const FitResult r = fit(p, o);
  const std::string msg = warning(r, "not identifiable");
  CHECK_THAT(msg, Contains("kp/k1, kc/k1, phi_f*sqrt(k1)"));
  CHECK_THAT(msg, Contains("contact_time"));
  CHECK_THAT(msg, Contains("pull_off"));
  // The determined combinations are still recovered (noise-free data).
  auto at = [&](Param q) { return r.values[static_cast<std::size_t>(q)]; };
  const auto& t = ex.truth;
  CHECK_THAT(at(Param::kp) / at(Param::k1), WithinRel(t.kp / t.k1, 1e-6));
  CHECK_THAT(at(Param::kc) / at(Param::k1), WithinRel(t.kc / t.k1, 1e-6));
  CHECK_THAT(at(Param::phi_f) * std::sqrt(at(Param::k1)), WithinRel(t.phi_f * std::sqrt(t.k1), 1e-6));
}

TEST_CASE("kc = 0 below v*: restitution fixes one combination, contact time a second, v > v* the third",
          "[identifiability]") {
  // kc = 0, v0 ≤ v*: e = √(k1/k2), k2/k1 = 1 + (kp/k1 − 1) v0/v*, so e(v) depends only on
  // (kp/k1 − 1)/v* ∝ (kp/k1 − 1)²/(kp/k1 φf √k1): two degenerate directions in (k1, kp, φf).
  synthetic::Example ex = synthetic::moderate();
  ex.truth.kc = 0.0;
  ex.preloads.clear();
  ex.velocities = synthetic::log_spaced(0.02, 1.5, 10);  // v* = 1.93 m/s
  auto f3 = synthetic::default_free();
  f3.erase(f3.begin() + 2);  // k1, kp, phi_f
  auto degeneracies = [&](const synthetic::Example& x) {
    Evaluator e(synthetic::problem(x, false, 1, f3));
    std::vector<double> u;
    for (std::size_t i = 0; i < e.size(); ++i) u.push_back(e.coordinates()[i].to_unit(get(x.truth, f3[i].param)));
    return analyse(e, u).degeneracies.size();
  };
  CHECK(degeneracies(ex) == 2);
  // Contact times (model.md §4) add the time scale √(m*/k1), but below v* they too see only k2/k1.
  ex.contact_velocities = {0.1, 0.5};
  CHECK(degeneracies(ex) == 1);
  // Beyond v*: e² = 1 − (v*/v0)² (1 − k1/kp) separates kp/k1 from v*.
  ex.velocities.push_back(3.0);
  ex.velocities.push_back(5.0);
  CHECK(degeneracies(ex) == 0);

  // The advice names what is missing: restitution above v*.
  ex.velocities.resize(10);
  FitOptions o;
  o.optimizer.max_evaluations = 1500;
  const FitResult r = fit(synthetic::problem(ex, false, 1, f3), o);
  CHECK_THAT(warning(r, "not identifiable"), Contains("restitution above v* = "));
}

TEST_CASE("noise-free data: relative singular values and correlations are well defined", "[identifiability]") {
  const auto ex = synthetic::beyond_delta_star();
  const Problem p = synthetic::problem(ex, true, 5);
  Evaluator e(p);
  std::vector<double> u;
  for (std::size_t i = 0; i < e.size(); ++i) u.push_back(e.coordinates()[i].to_unit(get(ex.truth, p.free[i].param)));
  const Uncertainty unc = analyse(e, u);
  CHECK(unc.degeneracies.empty());
  CHECK(unc.dof == 12);
  CHECK(unc.singular_values.front() == 1.0);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK_THAT(unc.correlation[i][i], WithinRel(1.0, 1e-12));
    for (std::size_t j = 0; j < 4; ++j) CHECK_THAT(unc.correlation[i][j], WithinAbs(unc.correlation[j][i], 1e-12));
  }
  // Covariance scaled by the reduced χ² only when it exceeds 1 (std ∝ √(χ²/dof) then).
  CHECK(unc.scaled == (unc.reduced_chi2 > 1.0));
  CHECK_THAT(unc.reduced_chi2, WithinRel(unc.chi2 / 12, 1e-14));
}

TEST_CASE("a parameter on its bound is reported", "[identifiability]") {
  // Cohesionless truth (kc = 0 ends on its lower bound); restitution across v* and contact
  // times below it identify k1, kp, φf (see the previous test).
  synthetic::Example ex = synthetic::moderate();
  ex.truth.kc = 0.0;
  ex.preloads.clear();
  ex.velocities = synthetic::log_spaced(0.02, 5.0, 12);
  ex.contact_velocities = {0.1, 0.5};
  FitOptions o;
  o.optimizer.max_evaluations = 2000;
  const FitResult r = fit(synthetic::problem(ex, false), o);
  CHECK_THAT(warning(r, "on bound"), Contains("kc = 0 is at its lower bound"));
  CHECK(r.values[2] == 0.0);
  CHECK_THAT(r.values[0], WithinRel(ex.truth.k1, 1e-6));
}
