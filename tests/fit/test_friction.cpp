// Friction calibration (src/fit/friction.hpp, docs/fit.md "Friction calibration"): oblique targets
// on the engine, the sliding limit's closed form (analytic/closed_forms.hpp), and the recovery of
// μ and k_t/k1 from e_t and rebound-angle data made by the engine.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analytic/closed_forms.hpp"
#include "fit/fit.hpp"
#include "fit/friction.hpp"
#include "section5.hpp"

using namespace luding;
using namespace luding::fit;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Solid sphere (m = 1, R = 0.25) on a wall, the model.md §5 law with kc = 0 (no adhesion, f0 = 0):
// m* = 1, I = 2/5 m R², m_t = 1/(1/m + R²/I) = 2/7, so m*/m_t = 1 + m* R²/I = 7/2.
constexpr double kMassRatio = 3.5;
model::Scene sphere_on_wall() {
  model::Scene s = testing::scene(0.1);
  s.tangential.m_t = 1.0 / kMassRatio;
  s.tangential.lever_i = 1.0 / (0.4 * 0.25);  // R/I
  return s;
}
model::LawParams law(double mu, double kt_k1) {
  model::LawParams p = testing::table(0);
  p.tangential = {mu, kt_k1, 0.0};  // γ_n = 0 here anyway: no tangential damping
  return p;
}

std::shared_ptr<ObliqueTarget> target(Oblique q, int i, double speed, double angle, double value, double sigma) {
  return std::make_shared<ObliqueTarget>(q, i, speed * std::cos(angle * M_PI / 180.0), angle, value, sigma,
                                         sphere_on_wall(), engine::SolverConfig{});
}

// e_t and the rebound angle at |v| = speed over `angles`, from the engine at `truth`, with an
// optional Gaussian noise of σ (a fixed seed: one realisation).
Problem oblique_problem(const model::LawParams& truth, const std::vector<double>& angles, double speed,
                        double sigma_et, double sigma_angle, unsigned noise_seed = 0) {
  Problem p;
  p.base = truth;
  p.m_eff = 1.0;
  std::mt19937 rng(noise_seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto noise = [&](double s) { return noise_seed ? s * n01(rng) : 0.0; };
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const auto et = target(Oblique::restitution_tangential, int(i), speed, angles[i], 0.0, 1.0);
    const auto ra = target(Oblique::rebound_angle, int(i), speed, angles[i], 0.0, 1.0);
    p.residuals.push_back(target(Oblique::restitution_tangential, int(i), speed, angles[i],
                                 et->model(truth) + noise(sigma_et), sigma_et));
    p.residuals.push_back(
        target(Oblique::rebound_angle, int(i), speed, angles[i], ra->model(truth) + noise(sigma_angle), sigma_angle));
  }
  return p;
}

FreeParameter free_param(Param q, double lo, double hi) {
  FreeParameter f;
  f.param = q;
  f.lo = lo;
  f.hi = hi;
  return f;
}
}  // namespace

TEST_CASE("oblique targets: the friction parameters reach the engine through the law", "[friction]") {
  // k_t/k1 and μ are read from LawParams::tangential at every call (eq. 12 with the fitted k1).
  const auto et = target(Oblique::restitution_tangential, 0, 0.15, 20, 0.0, 1.0);
  const double a = et->model(law(0.3, 1.0)), b = et->model(law(0.3, 2.0 / 7.0)), c = et->model(law(0.05, 1.0));
  CHECK(a != b);
  CHECK(a != c);
  CHECK(et->model(law(0.3, 1.0)) == a);  // deterministic
  // μ = 0: no tangential force, u passes unchanged (e_t = −1) and the centres keep tan θ e_n⁻¹.
  const model::LawParams frictionless = law(0.0, 1.0);
  CHECK_THAT(et->model(frictionless), WithinAbs(-1.0, 1e-12));
  const auto ra = target(Oblique::rebound_angle, 0, 0.15, 20, 0.0, 1.0);
  const double en = target(Oblique::restitution, 0, 0.15, 20, 0.0, 1.0)->model(frictionless);
  CHECK_THAT(ra->model(frictionless), WithinAbs(std::atan(std::tan(20 * M_PI / 180) / en) * 180 / M_PI, 1e-9));
  CHECK(et->datum().abscissa_kind == fit::Abscissa::angle_deg);
  CHECK(et->datum().target == fit::Quantity::restitution_tangential);
}

TEST_CASE("sliding limit: e_t = -1 + (1 + m* R^2/I) mu (1 + e_n) cot(theta), engine against closed form",
          "[friction]") {
  // kc = f0 = 0, γ_t = 0, k_t = k1: at μ = 0.1 and θ ≥ 45° the stick force k_t u_in t outruns the
  // cone μ k1 v_n t from the first instant (tan θ > μ k1/k_t) and u never reaches 0 (e_t < 0): the
  // contact slides throughout (no `stick` event). Then F_t = −μ F_n exactly and the only error is the
  // integration of ∫ F_n dt (GSL rel_tol 1e-10): 1e-9 is that with margin. e_n is the closed form
  // of model.md §4 (kc = 0, v_n ≤ v*: e = √(k1/k2)), independent of the engine.
  const double mu = 0.1, speed = 0.15;
  for (double angle : {45.0, 60.0, 70.0, 80.0}) {
    INFO("angle " << angle);
    const double vn = speed * std::cos(angle * M_PI / 180.0);
    const double en = analytic::closed::e_kc0(law(mu, 1.0), 1.0, vn);
    const auto et = target(Oblique::restitution_tangential, 0, speed, angle, 0.0, 1.0);
    const model::CollisionResult r = et->run(law(mu, 1.0));
    for (const model::Event& e : r.events) CHECK(e.kind != model::EventKind::stick);
    CHECK_THAT(r.restitution, WithinAbs(en, 1e-9));
    CHECK_THAT(et->model(law(mu, 1.0)), WithinAbs(analytic::closed::e_t_sliding(kMassRatio, mu, en, angle), 1e-9));
    const auto ra = target(Oblique::rebound_angle, 0, speed, angle, 0.0, 1.0);
    CHECK_THAT(ra->model(law(mu, 1.0)), WithinAbs(analytic::closed::rebound_angle_sliding_deg(mu, en, angle), 1e-7));
  }
}

TEST_CASE("a fit on sliding-regime data (closed form) recovers mu", "[friction]") {
  // Data from the closed forms alone; the fit runs the engine. Noise-free: μ to 1e-6.
  const double mu = 0.1, speed = 0.15;
  Problem p;
  p.base = law(NAN, 1.0);
  p.m_eff = 1.0;
  int i = 0;
  for (double angle : {45.0, 55.0, 65.0, 75.0}) {
    const double vn = speed * std::cos(angle * M_PI / 180.0);
    const double en = analytic::closed::e_kc0(p.base, 1.0, vn);
    p.residuals.push_back(target(Oblique::restitution_tangential, i, speed, angle,
                                 analytic::closed::e_t_sliding(kMassRatio, mu, en, angle), 0.01));
    p.residuals.push_back(target(Oblique::rebound_angle, i++, speed, angle,
                                 analytic::closed::rebound_angle_sliding_deg(mu, en, angle), 0.5));
  }
  p.free = {free_param(Param::mu, 0.01, 1.0)};
  const FitResult r = luding::fit::fit(p, FitOptions{});
  REQUIRE(r.params.size() == 1);
  CHECK(r.converged);
  CHECK_THAT(r.values[0], WithinRel(mu, 1e-6));
  CHECK_THAT(r.law.tangential.mu, WithinRel(mu, 1e-6));
}

TEST_CASE("mu and k_t/k1 from e_t and rebound angles made by the engine: truth within the intervals",
          "[friction]") {
  // Small angles stick (e_t = −cos ω_t t_c: k_t), large ones slide (μ): both determined.
  const model::LawParams truth = law(0.25, 2.0 / 7.0);
  const std::vector<double> angles{3, 6, 10, 15, 20, 30, 40, 50, 60, 70};
  SECTION("noise-free: the truth itself, to 1e-6") {
    Problem p = oblique_problem(truth, angles, 0.15, 0.02, 0.5);
    p.free = {free_param(Param::mu, 0.02, 1.0), free_param(Param::kt_k1, 0.05, 2.0)};
    const FitResult r = luding::fit::fit(p, FitOptions{});
    REQUIRE(r.params.size() == 2);
    CHECK(r.converged);
    CHECK_THAT(r.values[0], WithinRel(0.25, 1e-6));
    CHECK_THAT(r.values[1], WithinRel(2.0 / 7.0, 1e-6));
  }
  SECTION("with noise (one fixed realisation, sigma 0.02 on e_t and 0.5 deg): truth within 2 sigma") {
    // A 2σ interval holds the truth with ~95 % probability per parameter; seed 7 is the first
    // seed tried, not a chosen one.
    Problem p = oblique_problem(truth, angles, 0.15, 0.02, 0.5, 7);
    p.free = {free_param(Param::mu, 0.02, 1.0), free_param(Param::kt_k1, 0.05, 2.0)};
    const FitResult r = luding::fit::fit(p, FitOptions{});
    REQUIRE(r.profiles.intervals.size() == 2);
    const double t[2] = {0.25, 2.0 / 7.0};
    for (std::size_t k = 0; k < 2; ++k) {
      const Interval& v = r.profiles.intervals[k];
      INFO(param_symbol(r.params[k]) << " = " << r.values[k] << " in [" << v.lo_2sigma << ", " << v.hi_2sigma
                                     << "] (" << fit::interval_kind_name(v.kind) << ")");
      CHECK(v.lo_2sigma < v.lo);
      CHECK(v.lo_2sigma <= t[k]);
      CHECK(t[k] <= v.hi_2sigma);
      CHECK(v.hi - v.lo > 0.0);
    }
  }
}
