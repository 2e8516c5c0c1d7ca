#include "advice.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "fit/text.hpp"

namespace luding::fit {

namespace {

bool is_free(const Evaluator& e, Param q) {
  const auto& c = e.coordinates();
  return std::any_of(c.begin(), c.end(), [&](const Coordinate& x) { return x.param() == q; });
}

struct Series {
  Quantity target = Quantity::restitution;
  std::vector<std::size_t> rows;  // residual indices, sorted by abscissa
  int sign_changes = 0;
  double chi2 = 0.0;
};

std::map<std::string, Series> by_target(const Evaluator& e, const Point& pt) {
  std::map<std::string, Series> out;  // by name: the diagnosis takes the kinds in that order
  const auto& res = e.problem().residuals;
  for (std::size_t i = 0; i < res.size(); ++i) {
    const Quantity q = res[i]->datum().target;
    if (q == Quantity::prior) continue;
    Series& s = out[quantity_name(q)];
    s.target = q;
    s.rows.push_back(i);
  }
  for (auto& [name, s] : out) {
    std::sort(s.rows.begin(), s.rows.end(),
              [&](auto a, auto b) { return res[a]->datum().abscissa < res[b]->datum().abscissa; });
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      const double w = pt.weighted[s.rows[k]];
      s.chi2 += w * w;
      if (k > 0 && (w > 0) != (pt.weighted[s.rows[k - 1]] > 0)) ++s.sign_changes;
    }
  }
  return out;
}

// The change that would let the law follow this kind of data.
std::string shape_advice(const Evaluator& e, Quantity target) {
  if (target == Quantity::restitution) {
    if (!is_free(e, Param::e) && !is_free(e, Param::gamma_n))
      return "free e (damping: restitution below 1 at low speed needs it)";
    return "check the restitution data: the law gives e(v) constant below v* and, with adhesion, rising from "
           "sticking at low v; a trend it cannot make points at another mechanism (or a misread velocity)";
  }
  if (target == Quantity::pull_off) {
    if (!is_free(e, Param::f0) && e.problem().f0_available) return "free f0 (a preload-independent pull-off, eq. 5)";
    // eq. (5) with k2 of eq. (3): -kc*delta_min = -kc (k2 - k1) delta_max / (k2 + kc), k2 - k1 proportional
    // to delta_max below delta*: quadratic in the preload there, linear beyond delta* (k2 = kp).
    return "add pull_off at another preload or check the preloads: the law's pull-off f0 - kc*delta_min grows "
           "as the square of the preload well below delta* and linearly beyond it";
  }
  if (target == Quantity::contact_time) return "free k1 or check the contact times (they set sqrt(m*/k1))";
  return "check these data";
}

}  // namespace

std::string poor_fit_diagnosis(const Evaluator& e, const Point& pt, double reduced_chi2) {
  std::string shape;
  for (const auto& [name, s] : by_target(e, pt)) {
    const std::size_t n = s.rows.size();
    // Random signs change (n − 1)/2 times on average; a third of that or less is a pattern, and
    // so is every residual of a kind on one side by more than 2σ on average (a missing mechanism);
    // the poor fit is known already, the question is only which explanation fits it.
    const bool one_sided = n >= 2 && s.sign_changes == 0 && s.chi2 > 4.0 * double(n);
    const bool trend =
        n >= 3 && s.sign_changes <= std::max<int>(1, static_cast<int>((n - 1) / 3)) && s.chi2 > 2.0 * double(n);
    if (!one_sided && !trend) continue;
    const Datum& a = e.problem().residuals[s.rows.front()]->datum();
    const Datum& b = e.problem().residuals[s.rows.back()]->datum();
    shape += (shape.empty() ? "" : "; ") + std::string("the law cannot follow the shape of the ") + name +
             " data (inconsistent with the law "
             "together with the other data): from " +
             abscissa_name(a.abscissa_kind) + " " + num(a.abscissa) + " to " + num(b.abscissa) +
             " the measured values go " + num(a.measured) + " to " + num(b.measured) + ", the fitted model " +
             num(pt.model[s.rows.front()]) + " to " + num(pt.model[s.rows.back()]) + " (residuals change sign " +
             std::to_string(s.sign_changes) + " times): " + shape_advice(e, s.target);
  }
  if (!shape.empty()) return shape;
  return "the residuals have no pattern along the velocity or preload: the sigmas look too small by about a factor " +
         num(std::sqrt(reduced_chi2)) + " (or the data contradict each other); check the stated sigmas";
}

namespace {

// What the data ask for, in physical words, when k1 sits on a bound: the factor from Hertz, and
// never a bound further from the material prior k_H (docs/fit.md "Warnings").
std::string k1_bound_advice(const BoundContext& b) {
  const double f = b.value / b.k_hertz;
  const std::string how = f < 1.0 ? "softer than Hertz by a factor " + num(1.0 / f, 3) + " or more"
                                  : "stiffer than Hertz by a factor " + num(f, 3) + " or more";
  const bool away = b.at_lower ? b.value <= b.k_hertz : b.value >= b.k_hertz;  // widening leaves k_H
  std::string s = "the data ask for a contact " + how + " (k1/k_H = " + num(f, 3) + ", k_H = " + num(b.k_hertz, 4) +
                  " N/m by eq. 1)";
  if (!away)
    return s + "; the bound lies between the fit and Hertz: move it towards k_H (" +
           std::string(b.at_lower ? "lower" : "upper") + " bound " + num(b.k_hertz, 4) + ")";
  return s +
         "; a bound further from the material is no remedy: check youngsModulus/poissonsRatio, the radius and "
         "the velocities, or read the mechanism the fitted law uses instead (the other warnings)";
}

std::string physical_words(const BoundContext& b) {
  const Param q = b.param;
  if (q == Param::kp)
    return b.at_lower ? "the data ask for no plastic dissipation (kp -> k1: an elastic contact)"
                      : "the data ask for more plastic dissipation than kp/k1 = " + num(b.value / b.k1, 3);
  if (q == Param::phi_f)
    return b.at_lower ? "the data ask for plastic flow from the smallest overlaps (phi_f -> 0: every impact goes "
                        "beyond delta*, where e is set by kp/k1 alone)"
                      : "the data ask for no plastic limit (phi_f -> 1: delta* beyond every overlap)";
  if (q == Param::kc) return "the data ask for an adhesion stiffness above kc/k1 = " + num(b.value / b.k1, 3);
  if (q == Param::e) return "the data ask for more damping than e = " + num(b.value, 3) + " gives";
  if (q == Param::gamma_n) return "the data ask for more damping than gamma_n = " + num(b.value, 3) + " N s/m gives";
  if (q == Param::f0) return "the data ask for a constant pull-off stronger than f0 = " + num(b.value, 3) + " N";
  return "the data ask for " + std::string(param_symbol(q)) + " beyond the bound";
}

}  // namespace

std::string bound_advice(const BoundContext& b) {
  const std::string s = param_symbol(b.param);
  const double lo = b.lo, hi = b.hi;
  if (b.param == Param::kc && b.at_lower && lo == 0.0)
    return "the data need no adhesion stiffness: fix kc = 0 (drop it from free)";
  if (b.param == Param::f0 && !b.at_lower && hi == 0.0)
    return "the data need no constant pull-off: fix f0 = 0 (drop it from free)";
  if (b.param == Param::e && !b.at_lower && hi == 1.0) return "the data need no damping: drop e from free (e = 1)";
  if (b.param == Param::gamma_n && b.at_lower && lo == 0.0) return "the data need no damping: drop gamma_n from free";
  if (b.param == Param::k1 && std::isfinite(b.k_hertz)) return k1_bound_advice(b);
  const std::string words = physical_words(b);
  // A physical limit (e = 0.05 of the table, phi_f = 1) cannot be widened.
  if ((b.param == Param::phi_f && !b.at_lower && hi >= 1.0) || (b.param == Param::e && b.at_lower))
    return words + "; the bound is the parameter's domain: the data ask for more than the law allows";
  const double wider = b.at_lower ? (lo > 0.0 ? lo / 10.0 : lo * 10.0) : (hi > 0.0 ? hi * 10.0 : hi / 10.0);
  return words + "; if that is physical, widen free." + s + " (" + (b.at_lower ? "lower" : "upper") + " bound to " +
         num(wider) + (b.derived ? ", the bound was derived: docs/fit.md \"Bounds\"" : "") +
         "); if not, the data ask for more than the law allows: check their sign and units";
}

}  // namespace luding::fit
