#include "fit.hpp"

#include "fit/material.hpp"
#include "fit/multifidelity.hpp"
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
    // The box's largest kp against its smallest k1 (the coordinates' own bounds; a fixed k1 is
    // the law's). Bounds of kp are absolute stiffnesses, not kp/k1: say so, it is the usual slip.
    double kp_hi = NAN, k1_lo = e.law(u).k1;
    for (const Coordinate& c : e.coordinates()) {
      if (c.param() == Param::kp) kp_hi = c.hi();
      if (c.param() == Param::k1) k1_lo = c.lo();
    }
    std::ostringstream msg;
    msg << "free.kp: kp > k1 is impossible within the bounds: the largest kp is " << kp_hi
        << " N/m and the smallest k1 " << k1_lo
        << " N/m (kp's bounds are absolute stiffnesses in N/m, not the ratio kp/k1)";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

namespace {

// The search: for a replay fit (Problem::continuum) the continuum law's global search first,
// its basins polished in the replay beside the replay's own global stage (fit/multifidelity.hpp).
OptimizerSummary search(Evaluator& e, const FitOptions& o) {
  if (e.problem().continuum.empty()) return minimize(e, o.optimizer);
  const ContinuumBasins c = continuum_basins(e.problem(), o.optimizer);
  OptimizerSummary s = minimize(e, replay_options(e, o.optimizer, c));
  s.basins = basin_report(e, s, c);
  if (!c.error.empty()) s.basins.push_back({"continuum search failed: " + c.error, {}, NAN, NAN});
  return s;
}

// A profile step found a lower χ² than the optimum: the polish restarts from there (up to
// `rounds` times), with the local stages only; still lower after that: not converged.
void polish_from_profiles(Evaluator& e, FitResult& r, const FitOptions& o, int rounds = 3) {
  int k = 0;
  for (; k < rounds && !r.profiles.lower_u.empty(); ++k) {
    const long given = o.optimizer.max_evaluations;  // an explicit budget is a hard limit
    const long left = given > 0 ? given - r.optimizer.evaluations : std::max<long>(200, r.optimizer.max_evaluations / 4);
    if (left < 20) break;
    OptimizerOptions po = o.optimizer;
    po.skip_global = true;
    po.basins = {{"profile_" + std::to_string(k + 1), r.profiles.lower_u, r.profiles.lower_objective}};
    po.restarts = po.agree_restarts = 0;
    po.global_rounds = 1;
    po.extend_factor = 1.0;
    if (!e.problem().continuum.empty()) po.confirm_tolerance = 0.01;
    po.max_evaluations = left;
    const OptimizerSummary s = minimize(e, po);
    r.optimizer.evaluations += s.evaluations;
    r.optimizer.stages.insert(r.optimizer.stages.end(), s.stages.begin(), s.stages.end());
    r.optimizer.minima.insert(r.optimizer.minima.end(), s.minima.begin(), s.minima.end());
    r.optimizer.u_best = e.best_u();
    r.optimizer.objective = e.best_objective();
    r.optimizer.converged = s.converged, r.optimizer.not_converged = s.not_converged, r.optimizer.status = s.status;
    r.uncertainty = analyse(e, e.best_u(), o.uncertainty);
    r.profiles = intervals(e, e.best_u(), r.uncertainty, o.profile);
  }
  if (!r.profiles.lower_u.empty()) {
    r.optimizer.converged = false;
    r.optimizer.not_converged = "a profile excursion found chi^2 = " + std::to_string(r.profiles.lower_objective) +
                                " below the reported " + std::to_string(r.optimizer.objective) +
                                " after " + std::to_string(k) + " re-polishes (budget or rounds used up)";
  }
}

FreeParameter* free_of(Problem& p, Param q) {
  for (auto& f : p.free)
    if (f.param == q) return &f;
  return nullptr;
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

// The start point (the case's parameters where given, else the box centre) must evaluate: a
// forward model that fails there is an input error naming the datum (exit 2). Elsewhere in the
// search a failure is an infeasible point (Evaluator::tolerate_failures).
void check_start(Evaluator& e) {
  try {
    e.evaluate(e.start());
  } catch (const EvaluationError& ex) {
    throw std::invalid_argument(std::string(ex.what()) + " (at the start point of the fit: check this datum and the "
                                "parameters the case gives)");
  }
  e.tolerate_failures(true);
}

// Derived ("auto") kc bounds span up to 10¹³ N/m above 0; the shifted-log map's default shift
// 10⁻³·hi then puts every kc below ~10⁷ N/m within 10⁻⁶ of u = 0, out of the search's reach (the
// global-minimum study, docs/fit.md: 39 of 50 auto-bounded fits missed the truth; with kc in
// [0, 1e5] they reach it). The shift becomes 10⁻³ of k1's lower bound: kc/k1 ≥ 10⁻³ resolved.
void shift_derived_kc(const Problem& given, Problem& p) {
  const FreeParameter* k1 = free_of(p, Param::k1);
  const double k_lo = k1 ? k1->lo : p.base.k1;
  for (std::size_t i = 0; i < p.free.size(); ++i)
    if (p.free[i].param == Param::kc && std::isnan(given.free[i].lo) && std::isnan(p.free[i].shift) && k_lo > 0.0)
      p.free[i].shift = 1e-3 * k_lo;
}

}  // namespace

// At a fixed dt k1 ≥ m* (π/(max_steps dt))² (the contact is at most π √(m*/k1) long); with
// dt = π √(m*/kp)/N the ratio kp/k1 ≤ (2 max_steps/N − 1)² (repaired and penalised like kp ≤ k1).
std::vector<std::string> bound_replay_work(Problem& p) {
  const ReplayWork& w = p.replay_work;
  std::vector<std::string> notes;
  if (!(w.m_eff > 0.0)) return notes;
  FreeParameter *k1 = free_of(p, Param::k1), *kp = free_of(p, Param::kp);
  if (!std::isnan(w.dt) && k1) {
    const double k_min = w.m_eff * std::pow(M_PI / (w.max_steps * w.dt), 2);
    if (k1->hi <= k_min)
      throw std::invalid_argument("free.k1: every k1 up to " + num(k1->hi) + " N/m needs more than " +
                                  num(w.max_steps) + " replay steps per contact at dem.dt = " + num(w.dt) +
                                  " s (k1 >= " + num(k_min) + " N/m needed): raise dem.dt or the bounds of k1");
    if (k1->lo < k_min) {
      notes.push_back("bounded work: free.k1 lower bound raised from " + num(k1->lo) + " to " + num(k_min) +
                      " N/m, below it a replay needs more than " + num(w.max_steps) + " steps per contact at dem.dt = " +
                      num(w.dt) + " s");
      k1->lo = k_min;
    }
  }
  if (!std::isnan(w.steps_per_period)) {
    const double ratio = std::pow(2.0 * w.max_steps / w.steps_per_period - 1.0, 2);
    const double k1_lo = k1 ? k1->lo : p.base.k1, kp_hi = kp ? kp->hi : p.base.kp;
    if (kp_hi > ratio * k1_lo) {
      p.max_kp_ratio = ratio;
      notes.push_back("bounded work: kp/k1 is limited to " + num(ratio) + " (the bounds allow " + num(kp_hi / k1_lo) +
                      "): above it a replay at dem.steps_per_period = " + num(w.steps_per_period) + " needs more than " +
                      num(w.max_steps) + " steps per contact");
    }
  }
  return notes;
}

FitResult fit(const Problem& given, const FitOptions& o) {
  Problem p = resolve_bounds(given);
  shift_derived_kc(given, p);
  const std::vector<std::string> work = bound_replay_work(p);
  Evaluator e(p);
  check_kp_feasible(e);
  FitResult r;
  r.warnings = reachability_warnings(e.problem());
  r.warnings.insert(r.warnings.end(), work.begin(), work.end());
  check_start(e);
  r.optimizer = search(e, o);
  if (e.failures() > 0)
    r.warnings.push_back("engine limit: " + std::to_string(e.failures()) + " of " + std::to_string(e.evaluations()) +
                         " evaluations failed in the forward model and were treated as infeasible points (first: " +
                         e.first_failure() + "); the fitted point is not one of them");
  if (r.optimizer.u_best.empty())
    throw std::runtime_error(
        "fit: no evaluated parameter set had a finite objective (kp > k1 held nowhere, "
        "or chi^2 overflowed: a sigma too small for the residuals)");
  r.uncertainty = analyse(e, r.optimizer.u_best, o.uncertainty);
  FitOptions fo = o;  // profiles within 2 s nominal CPU, a replay's 0.8 s, like its search (fit/multifidelity.hpp)
  double per_eval = 0.0;
  for (const auto& res : p.residuals) per_eval += res->nominal_seconds();
  const double seconds = p.continuum.empty() ? 2.0 : 0.8;
  fo.profile.max_evaluations = std::min<long>(o.profile.max_evaluations, std::max(20.0, seconds / per_eval));
  r.profiles = intervals(e, r.optimizer.u_best, r.uncertainty, fo.profile);
  polish_from_profiles(e, r, fo);
  const std::vector<double> u = r.optimizer.u_best;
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
  const auto more = fit_warnings(e, u, r.optimizer, r.uncertainty, r.optimizer.max_evaluations);
  for (const auto& w : more)  // the optimizer's own reason replaces the generic one (docs/fit.md step 8)
    if (r.optimizer.not_converged.empty() || w.rfind("not converged:", 0) != 0) r.warnings.push_back(w);
  if (!r.optimizer.not_converged.empty()) r.warnings.push_back("not converged: " + r.optimizer.not_converged);
  r.delta_star = model::delta_star(r.law);
  if (std::isfinite(p.m_eff)) {
    r.contact_time_kp = model::contact_period(p.m_eff, r.law.kp);
    r.dem_time_step = r.contact_time_kp / model::kMercuryStepsPerPeriod;
  }
  const auto sane = sanity_warnings(p, r.law, r.dem_time_step);
  r.warnings.insert(r.warnings.end(), sane.begin(), sane.end());
  return r;
}

}  // namespace luding::fit
