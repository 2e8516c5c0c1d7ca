#include "problem.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <sstream>

#include "fit/damping.hpp"

namespace luding::fit {

namespace {
void validate(const Problem& p) {
  if (p.free.empty()) throw std::invalid_argument("free: at least one parameter must be fitted");
  for (const auto& r : p.residuals)
    if (r->pair() >= (p.joint ? p.joint->pairs() : 1)) throw std::invalid_argument("a residual of a pair beyond the problem's");
  for (std::size_t i = 0; i < p.free.size() && !p.joint; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (p.free[i].param == p.free[j].param)
        throw std::invalid_argument(std::string("free.") + param_symbol(p.free[i].param) + ": listed twice");
  for (const auto& f : p.free)
    if (f.param == Param::e && !(p.m_eff > 0.0))
      throw std::invalid_argument("free.e: eq. (10) needs the effective mass (give the body densities)");
  const auto is_free = [&](Param q) {
    return std::any_of(p.free.begin(), p.free.end(), [&](const FreeParameter& f) { return f.param == q; });
  };
  if (is_free(Param::e) && is_free(Param::gamma_n))
    throw std::invalid_argument("free.gamma_n: free either e or gamma_n (both set the damping, eq. 10)");
  if (p.residuals.empty()) throw std::invalid_argument("targets: no data to fit");
  for (const auto& r : p.residuals) {
    const Datum& d = r->datum();
    if (!(d.sigma > 0.0) || !std::isfinite(d.sigma) || !std::isfinite(d.measured)) {
      std::ostringstream msg;
      msg << "targets." << quantity_name(d.target) << "[" << d.index << "]: needs a finite value and sigma > 0";
      throw std::invalid_argument(msg.str());
    }
  }
}

std::string describe(const Evaluator& e, const std::vector<double>& u) {
  std::ostringstream s;
  s.precision(10);
  const auto x = e.physical(u);
  for (std::size_t i = 0; i < x.size(); ++i)
    s << (i ? ", " : "") << free_name(e.problem(), i) << " = " << x[i];
  return s.str();
}
}  // namespace

std::string free_name(const Problem& p, std::size_t i) {
  if (i < p.names.size() && !p.names[i].empty()) return p.names[i];
  return param_symbol(p.free.at(i).param);
}

double ReplayWork::steps(double k1, double kp) const {
  const double contact = 0.5 * M_PI * (std::sqrt(m_eff / k1) + std::sqrt(m_eff / kp));
  return contact / (std::isnan(dt) ? M_PI * std::sqrt(m_eff / kp) / steps_per_period : dt);
}

Evaluator::Evaluator(Problem p) : problem_(std::move(p)) {
  validate(problem_);
  for (const auto& f : problem_.free) coords_.emplace_back(f);
  if (const unsigned h = engine::pool_helpers(problem_.threads, problem_.residuals.size()); h > 0)
    pool_ = std::make_shared<engine::WorkerPool>(h);
}

// The model value of every residual, in order; a residual's exception becomes an EvaluationError
// naming its datum (the first in target order, whichever thread ran it) — or, when failures are
// tolerated, NaN for that datum and the message in `failure`.
std::vector<double> Evaluator::models(const std::vector<model::LawParams>& laws, const std::vector<double>& u,
                                      std::string& failure) const {
  const auto& res = problem_.residuals;
  std::vector<double> m(res.size(), NAN);
  std::vector<std::exception_ptr> error(res.size());
  const std::function<void(std::size_t)> one = [&](std::size_t i) {
    try {
      m[i] = res[i]->model(laws[res[i]->pair()]);
    } catch (...) {
      error[i] = std::current_exception();
    }
  };
  if (pool_)
    pool_->run(res.size(), one);
  else
    for (std::size_t i = 0; i < res.size(); ++i) one(i);
  for (std::size_t i = 0; i < res.size(); ++i) {
    if (!error[i]) continue;
    const Datum& d = res[i]->datum();
    std::ostringstream msg;
    msg << "targets." << quantity_name(d.target) << "[" << d.index << "] at " << describe(*this, u) << ": ";
    try {
      std::rethrow_exception(error[i]);
    } catch (const std::exception& ex) {
      msg << ex.what();
    } catch (...) {
      msg << "unknown error";
    }
    if (!tolerate_) throw EvaluationError(msg.str());
    if (failure.empty()) failure = msg.str();
    m[i] = NAN;
  }
  return m;
}

std::vector<double> Evaluator::start() const {
  std::vector<double> u;
  for (std::size_t i = 0; i < coords_.size(); ++i) {
    const FreeParameter& f = problem_.free[i];
    const double base = get(problem_.base, f.param);
    const double x = !std::isnan(f.start)             ? f.start
                     : (base >= f.lo && base <= f.hi) ? base
                                                      : coords_[i].to_physical(0.5);
    u.push_back(coords_[i].to_unit(x));
  }
  return u;
}

std::vector<double> Evaluator::physical(const std::vector<double>& u) const {
  std::vector<double> x;
  for (std::size_t i = 0; i < coords_.size(); ++i) x.push_back(coords_[i].to_physical(u[i]));
  return x;
}

// The free values set, kp repaired (returns the violation), fixed forms derived, and a free e
// turned into γ_n with the (repaired, fitted) k1 by eq. (10) (fit/damping.hpp).
double Evaluator::assemble(const std::vector<double>& u, model::LawParams& law, double* kp_le_k1) const {
  law = problem_.base;
  for (std::size_t i = 0; i < coords_.size(); ++i) set(law, coords_[i].param(), coords_[i].to_physical(u[i]));
  double violation = repair_kp(law);
  if (kp_le_k1) *kp_le_k1 = violation;
  if (law.kp > problem_.max_kp_ratio * law.k1) {  // bounded replay work (fit.cpp): the same repair
    violation += std::log(law.kp / (problem_.max_kp_ratio * law.k1));
    law.kp = problem_.max_kp_ratio * law.k1;
  }
  if (problem_.derive) problem_.derive(law);
  for (std::size_t i = 0; i < coords_.size(); ++i)
    if (coords_[i].param() == Param::e) set_restitution(law, coords_[i].to_physical(u[i]), problem_.m_eff);
  return violation;
}

// A joint fit (Problem::joint): its map gives every pair's law; otherwise the one law above.
double Evaluator::assemble_all(const std::vector<double>& u, std::vector<model::LawParams>& laws, double* kp_le_k1) const {
  if (problem_.joint) return problem_.joint->laws(physical(u), laws, kp_le_k1);
  laws.resize(1);
  return assemble(u, laws[0], kp_le_k1);
}

std::vector<model::LawParams> Evaluator::laws(const std::vector<double>& u) const {
  std::vector<model::LawParams> all;
  assemble_all(u, all);
  return all;
}

model::LawParams Evaluator::law(const std::vector<double>& u) const { return laws(u).at(0); }

double Evaluator::evaluate_law_violation(const std::vector<double>& u) const {
  std::vector<model::LawParams> all;
  double kp_le_k1 = 0.0;
  assemble_all(u, all, &kp_le_k1);
  return kp_le_k1;
}

Point Evaluator::evaluate(const std::vector<double>& u) const {
  std::vector<model::LawParams> all_laws;
  Point pt;
  pt.violation = assemble_all(u, all_laws);
  pt.chi2 = 0.0;
  const std::vector<double> all = models(all_laws, u, pt.failure);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Datum& d = problem_.residuals[i]->datum();
    const double m = all[i];
    const double w = std::isfinite(m) ? (m - d.measured) / d.sigma : missing_penalty;
    pt.model.push_back(m);
    pt.weighted.push_back(w);
    pt.chi2 += w * w;
  }
  // kp ≤ k1 is evaluated at the repaired kp = k1 (1 + 1e-6) plus a penalty that grows linearly
  // with the violation, so the objective is continuous across the constraint and points back.
  // A datum whose forward model failed (an engine limit at a corner of the box, docs/fit.md
  // "Optimizer"): an infeasible point, penalised as a unit violation, never the best.
  if (!pt.failure.empty()) pt.violation += 1.0;
  pt.objective = pt.chi2 + 100.0 * (1.0 + pt.chi2) * pt.violation;
  return pt;
}

double Evaluator::objective(const std::vector<double>& u, bool accept_tie) {
  const Point pt = evaluate(u);
  ++evaluations_;
  if (!pt.failure.empty() && failures_++ == 0) first_failure_ = pt.failure;
  if (pt.violation == 0.0 && (pt.objective < best_f_ || (accept_tie && pt.objective == best_f_))) {
    best_f_ = pt.objective;
    best_u_ = u;
  }
  if (observer_) observer_(evaluations_, best_f_);
  return pt.objective;
}

}  // namespace luding::fit
