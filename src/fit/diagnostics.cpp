#include "diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "fit/advice.hpp"
#include "fit/material.hpp"
#include "fit/text.hpp"
#include "model/params.hpp"

namespace luding::fit {

namespace {

// Exponents come out of an SVD: snap them to the nearest 1/12 (−0.4999 → −0.5).
double snap(double w) {
  const double q = std::round(w * 12.0) / 12.0;
  return std::fabs(q - w) < 0.01 ? q : w;
}

std::string times_power(const std::string& sym, double a) {
  if (a == 1.0) return "*" + sym;
  if (a == -1.0) return "/" + sym;
  if (a == 0.5) return "*sqrt(" + sym + ")";
  if (a == -0.5) return "/sqrt(" + sym + ")";
  return "*" + sym + "^" + num(a, 3);
}

std::vector<Param> params_of(const Evaluator& e) {
  std::vector<Param> p;
  for (const auto& c : e.coordinates()) p.push_back(c.param());
  return p;
}

// The coordinates' names in warnings (free_name: a joint fit's say which pair's).
std::vector<std::string> names_of(const Evaluator& e) {
  std::vector<std::string> n;
  for (std::size_t i = 0; i < e.size(); ++i) n.push_back(free_name(e.problem(), i));
  return n;
}

bool has_target(const Problem& p, Quantity t) {
  return std::any_of(p.residuals.begin(), p.residuals.end(), [&](const auto& r) { return r->datum().target == t; });
}

// Which data would constrain a degenerate direction (docs/fit.md "Identifiability").
std::string advice(const Evaluator& e, const Degeneracy& d, const model::LawParams& law) {
  const Problem& p = e.problem();
  const auto params = params_of(e);
  auto involves = [&](Param q) {
    for (std::size_t j = 0; j < params.size(); ++j)
      if (params[j] == q && d.direction[j] != 0.0) return true;
    return false;
  };
  std::vector<std::string> tips;
  if (involves(Param::k1) && !has_target(p, Quantity::contact_time))
    tips.push_back("contact_time targets (they set the time scale sqrt(m*/k1))");
  if ((involves(Param::kc) || involves(Param::phi_f) || involves(Param::k1) || involves(Param::f0)) &&
      !has_target(p, Quantity::pull_off))
    tips.push_back("pull_off targets (the pull-off force f0 - kc*delta_min after a known preload is a force scale)");
  if (involves(Param::kp) && std::isfinite(p.m_eff)) {
    const double v_star = model::delta_star(law) * std::sqrt(law.k1 / p.m_eff);
    bool beyond = false;
    for (const auto& r : p.residuals)
      beyond |= r->datum().abscissa_kind == Abscissa::velocity && r->datum().abscissa > v_star;
    if (!beyond)
      tips.push_back("restitution above v* = " + num(v_star, 4) +
                     " m/s (beyond delta*, where kp separates from phi_f)");
  }
  if (tips.empty()) return "more data of another kind, or fixing one of them, would resolve it";
  std::string s = "it would be resolved by ";
  for (std::size_t i = 0; i < tips.size(); ++i) s += (i ? " or " : "") + tips[i];
  return s;
}

std::string degeneracy_warning(const Evaluator& e, const std::vector<double>& u, const Degeneracy& d) {
  const auto params = params_of(e);
  const auto names = names_of(e);
  const auto x = e.physical(u);
  const model::LawParams law = e.law(u);
  if (d.single) {
    std::size_t j = 0;
    while (j < d.direction.size() && d.direction[j] == 0.0) ++j;
    return "not identifiable: " + names[j] +
           " has no influence on the fitted data at the optimum; " + advice(e, d, law);
  }
  std::map<double, std::string> by_exponent;
  for (std::size_t j = 0; j < params.size(); ++j)
    if (d.direction[j] != 0.0) {
      std::string& list = by_exponent[snap(d.direction[j])];
      if (!list.empty()) list += ", ";
      list += names[j];
    }
  std::string moves;
  for (auto it = by_exponent.rbegin(); it != by_exponent.rend(); ++it)
    moves += (moves.empty() ? "" : " and ") + it->second + " by s" + (it->first == 1.0 ? "" : "^" + num(it->first, 3));
  return "not identifiable: the data fix only " + determined_combinations(d, params, x, names) + " (scaling " + moves +
         " leaves every model value unchanged, relative singular value " + num(d.singular_value, 2) + "); " +
         advice(e, d, law);
}

}  // namespace

std::string determined_combinations(const Degeneracy& d, const std::vector<Param>& params,
                                    const std::vector<double>& x, const std::vector<std::string>& names) {
  const auto name = [&](std::size_t j) {
    return j < names.size() && !names[j].empty() ? names[j] : std::string(param_symbol(params[j]));
  };
  std::vector<std::size_t> inv;
  for (std::size_t j = 0; j < params.size(); ++j)
    if (d.direction[j] != 0.0) inv.push_back(j);
  std::size_t ref = inv.empty() ? 0 : inv[0];  // k1 comes first when free; else the largest
  for (std::size_t j : inv)
    if (params[j] == Param::k1 || (params[ref] != Param::k1 && std::fabs(d.direction[j]) > std::fabs(d.direction[ref])))
      ref = j;
  const bool at_zero = std::any_of(inv.begin(), inv.end(), [&](std::size_t j) { return x[j] == 0.0; });
  std::string out;
  for (std::size_t j : inv) {
    if (j == ref) continue;
    const std::string term =
        at_zero ? "a combination of " + name(j) + " and " + name(ref)
                : name(j) + times_power(name(ref), snap(-d.direction[j] / d.direction[ref]));
    out += (out.empty() ? "" : ", ") + term;
  }
  return out;
}

std::vector<std::string> reachability_warnings(const Problem& p) {
  std::vector<std::string> w;
  for (const auto& r : p.residuals) {
    const Datum& d = r->datum();
    const auto [lo, hi] = r->attainable();
    if (d.measured < lo - 3 * d.sigma || d.measured > hi + 3 * d.sigma)
      w.push_back("unreachable: targets." + std::string(quantity_name(d.target)) + "[" + std::to_string(d.index) +
                  "] value " + num(d.measured, 6) + " lies more than 3 sigma outside what the law can give [" +
                  num(lo, 6) + ", " + num(hi, 6) +
                  "]; check its sign and units (pull-off forces are negative, "
                  "0 <= e <= 1, contact times > 0) or drop it");
  }
  return w;
}

namespace {

void correlation_warnings(const std::vector<std::string>& names, const Uncertainty& unc, std::vector<std::string>& w) {
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = i + 1; j < names.size(); ++j)
      if (std::fabs(unc.correlation[i][j]) > 0.99)
        w.push_back("strongly correlated: " + names[i] + " and " + names[j] +
                    " (correlation " + num(unc.correlation[i][j], 5) +
                    "): only a combination of them is well determined; fix one of them, or add data of another "
                    "kind (contact_time targets, pull_off at another preload)");
}

void bound_warnings(const Evaluator& e, const std::vector<double>& u, std::vector<std::string>& w) {
  const auto x = e.physical(u);
  const double k1 = e.law(u).k1, k_hertz = hertz_k1(e.problem());
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (!(u[i] < 1e-6 || u[i] > 1.0 - 1e-6)) continue;
    const Coordinate& c = e.coordinates()[i];
    const std::string sym = param_symbol(c.param());
    const BoundOrigin origin = e.problem().free[i].origin;
    const bool lower = u[i] < 0.5;
    w.push_back("on bound: " + free_name(e.problem(), i) + " = " + num(x[i], 8) + " is at its " + (lower ? "lower" : "upper") +
                " bound (free." + sym + " = [" + num(c.lo(), 6) + ", " + num(c.hi(), 6) + "]" +
                (origin == BoundOrigin::given ? "" : ", " + std::string(bound_origin_name(origin))) +
                "); its interval is a profile (one-sided at the bound); " +
                bound_advice({c.param(), lower, c.lo(), c.hi(), x[i], k1, k_hertz, origin == BoundOrigin::derived}));
  }
}

// reduced χ² > max(2, 1 + 4 √(2/dof)): four standard deviations of χ²/dof above 1.
void poor_fit_warning(const Evaluator& e, const std::vector<double>& u, const Uncertainty& unc,
                      std::vector<std::string>& w) {
  if (!(unc.dof > 0 && unc.reduced_chi2 > std::max(2.0, 1.0 + 4.0 * std::sqrt(2.0 / unc.dof)))) return;
  const Point pt = e.evaluate(u);
  std::vector<std::size_t> order(pt.weighted.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](auto a, auto b) { return std::fabs(pt.weighted[a]) > std::fabs(pt.weighted[b]); });
  std::string worst;
  for (std::size_t k = 0; k < std::min<std::size_t>(3, order.size()); ++k) {
    const Datum& d = e.problem().residuals[order[k]]->datum();
    worst += (k ? ", " : "") + std::string(quantity_name(d.target)) + "[" + std::to_string(d.index) + "] (measured " +
             num(d.measured, 6) + ", model " + num(pt.model[order[k]], 6) + ", " + num(pt.weighted[order[k]], 3) +
             " sigma)";
  }
  w.push_back("poor fit: reduced chi^2 = " + num(unc.reduced_chi2, 4) + " with " + std::to_string(unc.dof) +
              " degrees of freedom; worst: " + worst + "; " + poor_fit_diagnosis(e, pt, unc.reduced_chi2));
}

// Local searches from the other starts: an equally good fit elsewhere means the data do not pin
// the parameters down; worse minima mean the landscape is multimodal.
void start_warnings(const Evaluator& e, const std::vector<double>& u, const OptimizerSummary& s, const Uncertainty& unc,
                    std::vector<std::string>& w) {
  std::string worse, equal;
  int n_worse = 0, n_equal = 0;
  for (const auto& m : s.minima) {
    // Apart: by more than 1e-3 of the box and more than 3 standard errors in some coordinate.
    bool apart = false;
    for (std::size_t i = 0; i < u.size(); ++i) {
      const double su = unc.std[i] / std::fabs(e.coordinates()[i].dx_du(u[i]));
      apart |= std::fabs(m.u[i] - u[i]) > std::max(1e-3, std::isfinite(su) ? 3.0 * su : 0.0);
    }
    if (!apart) continue;
    const auto xm = e.physical(m.u);
    std::string at;
    for (std::size_t i = 0; i < xm.size(); ++i)
      at += (i ? ", " : "") + free_name(e.problem(), i) + " = " + num(xm[i], 6);
    std::string& list = m.objective - s.objective < 1.0 ? equal : worse;
    ++(m.objective - s.objective < 1.0 ? n_equal : n_worse);
    list += (list.empty() ? "" : "; ") + m.origin + ": objective " + num(m.objective, 6) + " at " + at;
  }
  // One line per kind, listing the searches (docs/fit.md "Warnings").
  if (n_equal > 0)
    w.push_back("starts disagree: " + std::to_string(n_equal) + " local search" + (n_equal > 1 ? "es end" : " ends") +
                " at an equally good fit (objective within 1 of " + num(s.objective, 6) +
                ") at different parameters: " + equal +
                "; the data do not pin them down; fix one parameter or add contact_time targets or pull_off at "
                "another preload");
  if (n_worse > 0)
    w.push_back("local minima: " + std::to_string(n_worse) + " of " + std::to_string(s.minima.size()) +
                " local searches ended in worse minima than the best (objective " + num(s.objective, 6) +
                "): " + worse + "; the best is kept; if in doubt raise optimizer.starts or optimizer.max_evaluations");
}

}  // namespace

std::vector<std::string> fit_warnings(const Evaluator& e, const std::vector<double>& u, const OptimizerSummary& s,
                                      const Uncertainty& unc, long max_evaluations) {
  std::vector<std::string> w;
  for (const auto& d : unc.degeneracies) w.push_back(degeneracy_warning(e, u, d));
  correlation_warnings(names_of(e), unc, w);
  bound_warnings(e, u, w);
  poor_fit_warning(e, u, unc, w);
  if (!s.converged)
    w.push_back("not converged: the optimizer stopped with status " + s.status +
                (s.evaluations >= max_evaluations
                     ? " after the whole budget (optimizer.max_evaluations = " + std::to_string(max_evaluations) + ")"
                     : std::string()) +
                "; raise optimizer.max_evaluations or optimizer.max_seconds");
  start_warnings(e, u, s, unc, w);
  return w;
}

}  // namespace luding::fit
