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
  std::vector<std::size_t> rows;  // residual indices, sorted by abscissa
  int sign_changes = 0;
  double chi2 = 0.0;
};

std::map<std::string, Series> by_target(const Evaluator& e, const Point& pt) {
  std::map<std::string, Series> out;
  const auto& res = e.problem().residuals;
  for (std::size_t i = 0; i < res.size(); ++i)
    if (res[i]->datum().target != "prior") out[res[i]->datum().target].rows.push_back(i);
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
std::string shape_advice(const Evaluator& e, const std::string& target) {
  if (target == "restitution") {
    if (!is_free(e, Param::e) && !is_free(e, Param::gamma_n))
      return "free e (damping: restitution below 1 at low speed needs it)";
    return "check the restitution data: the law gives e(v) constant below v* and, with adhesion, rising from "
           "sticking at low v; a trend it cannot make points at another mechanism (or a misread velocity)";
  }
  if (target == "pull_off") {
    if (!is_free(e, Param::f0) && e.problem().f0_available) return "free f0 (a preload-independent pull-off, eq. 5)";
    // eq. (5) with k2 of eq. (3): -kc*delta_min = -kc (k2 - k1) delta_max / (k2 + kc), k2 - k1 proportional
    // to delta_max below delta*: quadratic in the preload there, linear beyond delta* (k2 = kp).
    return "add pull_off at another preload or check the preloads: the law's pull-off f0 - kc*delta_min grows "
           "as the square of the preload well below delta* and linearly beyond it";
  }
  if (target == "contact_time") return "free k1 or check the contact times (they set sqrt(m*/k1))";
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
             a.abscissa_name + " " + num(a.abscissa) + " to " + num(b.abscissa) + " the measured values go " +
             num(a.measured) + " to " + num(b.measured) + ", the fitted model " + num(pt.model[s.rows.front()]) +
             " to " + num(pt.model[s.rows.back()]) + " (residuals change sign " + std::to_string(s.sign_changes) +
             " times): " + shape_advice(e, name);
  }
  if (!shape.empty()) return shape;
  return "the residuals have no pattern along the velocity or preload: the sigmas look too small by about a factor " +
         num(std::sqrt(reduced_chi2)) + " (or the data contradict each other); check the stated sigmas";
}

std::string bound_advice(Param q, bool at_lower, double lo, double hi) {
  const std::string s = param_symbol(q);
  if (q == Param::kc && at_lower && lo == 0.0)
    return "the data need no adhesion stiffness: fix kc = 0 (drop it from free)";
  if (q == Param::f0 && !at_lower && hi == 0.0)
    return "the data need no constant pull-off: fix f0 = 0 (drop it from free)";
  if (q == Param::e && !at_lower && hi == 1.0) return "the data need no damping: drop e from free (e = 1)";
  if (q == Param::gamma_n && at_lower && lo == 0.0) return "the data need no damping: drop gamma_n from free";
  const double wider = at_lower ? (lo > 0.0 ? lo / 10.0 : lo * 10.0) : (hi > 0.0 ? hi * 10.0 : hi / 10.0);
  return "widen free." + s + " (" + (at_lower ? "lower" : "upper") + " bound to " + num(wider) +
         ") if the bound is not physical; if it is, the data ask for more than the law allows: check their sign and "
         "units";
}

}  // namespace luding::fit
