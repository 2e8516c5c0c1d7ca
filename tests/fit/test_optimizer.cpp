// The NLopt driver (src/fit/optimizer.hpp): budgets, statuses, errors from the objective, options.
#include <catch2/catch.hpp>

#include "closed_form.hpp"
#include "fit/fit.hpp"
#include "synthetic.hpp"

using namespace luding::fit;
using Catch::Matchers::Contains;

namespace {
// A residual that fails for stiff contacts (an engine hitting a real limit, say).
class Throwing : public Residual {
 public:
  explicit Throwing(double above = 1000)
      : Residual({Quantity::restitution, 7, 0.5, 0.01, Abscissa::velocity, 1.0}), above_(above) {}
  double model(const luding::model::LawParams& p) const override {
    if (p.k1 > above_) throw std::runtime_error("time limit reached");
    return 0.5;
  }

 private:
  double above_;
};
}  // namespace

TEST_CASE("an exception in the objective stops NLopt and is rethrown with the datum", "[optimizer]") {
  auto p = synthetic::problem(synthetic::moderate(), false);
  p.residuals.push_back(std::make_shared<Throwing>());
  Evaluator e(p);
  OptimizerOptions o;
  CHECK_THROWS_AS(minimize(e, o), EvaluationError);
  CHECK(e.evaluations() < 100);  // stopped at once, not after the budget
  CHECK_THROWS_WITH(fit(p, FitOptions{}),
                    Contains("targets.restitution[7] at k1 = ") && Contains("time limit reached"));
}

TEST_CASE("an engine limit away from the start is an infeasible point, not a failed fit", "[optimizer]") {
  // Issue 18: a corner of the search (k1 = 1.8e13) hit `max_events` and aborted the whole fit.
  // Here the forward model fails for k1 > 3e4 (the start, the box centre, is k1 = 3162 N/m).
  auto p = synthetic::problem(synthetic::moderate(), false);
  p.residuals.push_back(std::make_shared<Throwing>(3e4));
  const FitResult r = fit(p, FitOptions{});
  CHECK(std::isfinite(r.objective));
  CHECK(r.law.k1 <= 3e4);
  bool warned = false;
  for (const auto& w : r.warnings) warned |= w.rfind("engine limit:", 0) == 0 && w.find("time limit reached") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("the default budget is bounded in time for any data size", "[optimizer]") {
  CHECK(default_budget(4, 12, 4) == 4000);  // 250 n^2 at least 4000: 40 us per evaluation, 0.16 s
  CHECK(default_budget(6, 12, 8) == 9000);
  // 1e5 restitution data (3 us each nominal): 0.3 s per evaluation; before, the floor of 1000
  // evaluations made that 300 s. Now what costs 10 s nominal.
  const long big = default_budget(6, 100000, 0);
  CHECK(big == 33);
  CHECK(double(big) * 0.3 <= 10.0);
  CHECK(default_budget(6, 3000, 0) == 1000);  // 9 ms per evaluation: 1000 cost 9 s, still allowed
}

TEST_CASE("the evaluation budget holds for every pipeline", "[optimizer]") {
  const auto p = synthetic::problem(synthetic::sticking_window(), false);
  for (const char* alg : {"auto", "direct_l+sbplx+bobyqa", "crs2+bobyqa", "mlsl_lds+bobyqa", "isres+neldermead",
                          "direct_l_rand+cobyla", "esch+praxis", "sbplx", "bobyqa", "direct"}) {
    FitOptions o;
    o.optimizer.algorithm = alg;
    o.optimizer.max_evaluations = 300;
    const FitResult r = fit(p, o);
    INFO(alg);
    CHECK(r.evaluations <= 300);
    CHECK(r.optimizer.algorithm == (std::string(alg) == "auto" ? auto_algorithm() : alg));
    CHECK(std::isfinite(r.objective));
  }
}

TEST_CASE("a global stage alone never claims convergence", "[optimizer]") {
  FitOptions o;
  o.optimizer.algorithm = "direct_l";
  o.optimizer.max_evaluations = 200;
  const FitResult r = fit(synthetic::problem(synthetic::moderate(), false), o);
  CHECK_FALSE(r.converged);
  CHECK(r.optimizer.stages.size() == 1);
  CHECK(r.optimizer.stages[0].status == "maxeval_reached");
  bool warned = false;
  for (const auto& w : r.warnings) warned |= w.rfind("not converged", 0) == 0;
  CHECK(warned);
}

TEST_CASE("bad options and impossible bounds are errors with the key", "[optimizer]") {
  const auto p = synthetic::problem(synthetic::moderate(), false);
  FitOptions o;
  o.optimizer.algorithm = "lbfgs";
  CHECK_THROWS_WITH(fit(p, o), Contains("optimizer.algorithm: unknown stage 'lbfgs'") && Contains("crs2"));
  o.optimizer.algorithm = "bobyqa+crs2";
  CHECK_THROWS_WITH(fit(p, o), Contains("a global stage must come first"));
  auto q = p;
  q.free[0].lo = 2e7;  // k1 ≥ 2e7 > largest kp 1e7
  q.free[0].hi = 3e7;
  CHECK_THROWS_WITH(fit(q, FitOptions{}), Contains("free.kp: kp > k1 is impossible within the bounds: the largest kp "
                                                       "is 1e+07 N/m and the smallest k1 2e+07 N/m") &&
                                              Contains("not the ratio kp/k1"));
  auto r = p;
  r.free.push_back(r.free[0]);
  CHECK_THROWS_WITH(fit(r, FitOptions{}), Contains("free.k1: listed twice"));
}

TEST_CASE("progress reports come through the callback, monotone in evaluations and best", "[optimizer]") {
  FitOptions o;
  o.optimizer.max_evaluations = 500;
  long last = 0;
  double best = INFINITY;
  bool monotone = true;
  o.optimizer.progress = [&](const Progress& pr) {
    monotone &= pr.evaluations > last && pr.best <= best;
    last = pr.evaluations;
    best = pr.best;
  };
  const FitResult r = fit(synthetic::problem(synthetic::moderate(), false), o);
  CHECK(monotone);
  CHECK(last == r.evaluations);
}
