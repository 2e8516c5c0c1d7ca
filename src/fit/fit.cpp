#include "fit.hpp"

#include "fit/material.hpp"
#include "model/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace luding::fit {

namespace {

// kp > k1 must be possible somewhere in the box, else every point is penalised.
void check_kp_feasible(const Evaluator& e) {
  std::vector<double> u(e.size(), 0.0);
  for (std::size_t i = 0; i < e.size(); ++i) u[i] = e.coordinates()[i].param() == Param::kp ? 1.0 : 0.0;
  if (e.evaluate_law_violation(u) > 0.0) {
    const model::LawParams law = e.law(u);
    std::ostringstream msg;
    msg << "free: kp > k1 is impossible within the bounds (largest kp " << law.kp
        << " N/m does not exceed the smallest k1)";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

FitResult fit(const Problem& given, const FitOptions& o) {
  const Problem p = resolve_bounds(given);
  Evaluator e(p);
  check_kp_feasible(e);
  FitResult r;
  r.warnings = reachability_warnings(e.problem());
  r.optimizer = minimize(e, o.optimizer);
  if (r.optimizer.u_best.empty())
    throw std::runtime_error(
        "fit: no evaluated parameter set had a finite objective (kp > k1 held nowhere, "
        "or chi^2 overflowed: a sigma too small for the residuals)");
  const std::vector<double>& u = r.optimizer.u_best;
  for (const auto& c : e.coordinates()) {
    r.params.push_back(c.param());
    r.bounds.push_back({c.lo(), c.hi()});
  }
  r.k1_hertz = hertz_k1(p);
  r.values = e.physical(u);
  r.law = e.law(u);
  r.converged = r.optimizer.converged;
  r.evaluations = r.optimizer.evaluations;
  const Point pt = e.evaluate(u);
  r.objective = pt.objective;
  for (std::size_t i = 0; i < pt.model.size(); ++i) {
    const auto& res = *e.problem().residuals[i];
    r.residuals.push_back({res.datum(), pt.model[i], pt.weighted[i], res.method(r.law)});
    const std::string& m = r.residuals.back().method;
    if (!m.empty() && std::find(r.methods.begin(), r.methods.end(), m) == r.methods.end()) r.methods.push_back(m);
  }
  r.uncertainty = analyse(e, u, o.uncertainty);
  r.profiles = intervals(e, u, r.uncertainty, o.profile);
  const auto more = fit_warnings(e, u, r.optimizer, r.uncertainty, r.optimizer.max_evaluations);
  r.warnings.insert(r.warnings.end(), more.begin(), more.end());
  r.delta_star = model::delta_star(r.law);
  if (std::isfinite(p.m_eff)) {
    r.contact_time_kp = model::contact_period(p.m_eff, r.law.kp);
    r.dem_time_step = r.contact_time_kp / 50.0;
  }
  const auto sane = sanity_warnings(p, r.law, r.dem_time_step);
  r.warnings.insert(r.warnings.end(), sane.begin(), sane.end());
  return r;
}

}  // namespace luding::fit
