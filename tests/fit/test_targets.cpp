// Engine-backed targets (src/fit/targets.hpp) against model.md §4 closed forms, and the
// noise-free recovery on the real forward model.
#include <catch2/catch.hpp>
#include <chrono>

#include "closed_form.hpp"
#include "fit/fit.hpp"
#include "fit/targets.hpp"
#include "synthetic.hpp"

using namespace luding::fit;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
luding::model::Pair pair() { return {closed_form::m_eff(), 0.5 * closed_form::radius}; }

// The worked example on the engine: the same data layout as synthetic::problem.
Problem engine_problem(const synthetic::Example& ex, const std::string& method = "auto") {
  Problem p;
  p.base = ex.truth;
  p.free = synthetic::default_free();
  for (const auto& f : p.free) set(p.base, f.param, NAN);
  p.m_eff = closed_form::m_eff();
  luding::engine::SolverConfig cfg;
  cfg.method = *luding::engine::method_by_name(method);
  for (std::size_t i = 0; i < ex.velocities.size(); ++i) {
    const double e = closed_form::restitution(ex.truth, p.m_eff, ex.velocities[i]);
    p.residuals.push_back(std::make_shared<RestitutionTarget>(int(i), ex.velocities[i], e, ex.sigma_e, pair(), cfg));
  }
  for (std::size_t i = 0; i < ex.preloads.size(); ++i) {
    const double f = closed_form::pull_off(ex.truth, ex.preloads[i]);
    luding::engine::Preload load;
    load.force = ex.preloads[i];
    p.residuals.push_back(std::make_shared<PullOffTarget>(int(i), load, f, ex.sigma_f * std::fabs(f)));
  }
  return p;
}
}  // namespace

TEST_CASE("engine targets agree with the closed forms of model.md section 4", "[targets]") {
  const auto p = synthetic::sticking_window().truth;
  const double m = closed_form::m_eff();
  luding::engine::SolverConfig cfg;
  for (double v : {0.05, 0.3, 0.7, 0.8, 1.2, 3.0}) {
    const RestitutionTarget t(0, v, 0.0, 1.0, pair(), cfg);
    INFO("v0 = " << v);
    CHECK_THAT(t.model(p), WithinAbs(closed_form::restitution(p, m, v), 1e-9));
    CHECK(t.method(p) == "exact");
  }
  auto q = p;
  q.kc = 0.0;  // §4 contact time needs kc = 0, v0 ≤ v*
  const ContactTimeTarget ct(0, 0.3, 0.0, 1.0, pair(), cfg);
  CHECK_THAT(ct.model(q), WithinRel(closed_form::contact_time(q, m, 0.3), 1e-9));
  const ContactTimeTarget stuck(0, 0.8, 0.0, 1.0, pair(), cfg);
  CHECK(std::isnan(stuck.model(p)));  // inside the sticking window [0.724, 1.009] m/s
  for (double f : {0.005, 0.1}) {
    luding::engine::Preload load;
    load.force = f;
    CHECK_THAT(PullOffTarget(0, load, 0.0, 1.0).model(p), WithinRel(closed_form::pull_off(p, f), 1e-12));
  }
}

TEST_CASE("fixed ratios and damping follow a fitted k1", "[targets]") {
  FixedForms forms;
  forms.kp_ratio = 5.0;
  forms.restitution = 0.9;
  auto derive = derive_fixed(forms, pair(), {Param::k1, Param::phi_f});
  luding::model::LawParams p;
  p.k1 = 2000;
  p.kc = 300;
  derive(p);
  CHECK(p.kp == 10000);
  CHECK(p.kc == 300);  // absolute: stays
  // eq. (10): γ = 2 √(m* k1) |ln e| / √(π² + ln² e).
  const double le = std::log(0.9);
  CHECK_THAT(p.gamma_n,
             WithinRel(2 * std::sqrt(closed_form::m_eff() * 2000) * -le / std::sqrt(M_PI * M_PI + le * le), 1e-14));
  CHECK_FALSE(derive_fixed(forms, pair(), {Param::phi_f}));  // k1 fixed: nothing to follow
}

TEST_CASE("noise-free recovery on the engine, 12 restitution + 4 pull-off", "[targets][benchmark]") {
  for (const auto& ex : {synthetic::sticking_window(), synthetic::beyond_delta_star(), synthetic::moderate()}) {
    SECTION(ex.name) {
      const auto t0 = std::chrono::steady_clock::now();
      const FitResult r = fit(engine_problem(ex), FitOptions{});
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      WARN(ex.name << ": " << r.evaluations << " evaluations, " << s << " s, methods " << r.methods.size());
      CHECK(r.converged);
      for (std::size_t i = 0; i < r.params.size(); ++i)
        CHECK_THAT(r.values[i], WithinRel(get(ex.truth, r.params[i]), 1e-6));
      REQUIRE(r.methods.size() == 1);
      CHECK(r.methods[0] == "exact");
    }
  }
}
