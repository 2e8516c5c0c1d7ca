#include "manual.hpp"

#include <algorithm>
#include <cmath>

namespace luding::fit {

namespace {
struct Covariance {
  const FitResult& r;
  int index(Param q) const {
    for (std::size_t i = 0; i < r.params.size(); ++i)
      if (r.params[i] == q) return int(i);
    return -1;
  }
  double sd(Param q) const {
    const int i = index(q);
    return i < 0 ? 0.0 : r.uncertainty.std[i];
  }
  double cov(Param a, Param b) const {
    const int i = index(a), j = index(b);
    return i < 0 || j < 0 ? 0.0 : r.uncertainty.covariance[i][j];
  }
};

// Linear propagation to the ratio r = x/k1:
// var(r) = r² [var x/x² + var k1/k1² − 2 cov(x, k1)/(x k1)].
double ratio_sd(const Covariance& c, Param q, double x, double k1) {
  if (x == 0.0) return NAN;  // kc = 0: the relative terms are undefined
  if (c.index(q) < 0 && c.index(Param::k1) < 0) return 0.0;
  const double rr = x / k1, sx = c.sd(q), sk = c.sd(Param::k1);
  if (std::isnan(sx) || std::isnan(sk)) return NAN;
  const double v = rr * rr * (sx * sx / (x * x) + sk * sk / (k1 * k1) - 2 * c.cov(q, Param::k1) / (x * k1));
  return std::sqrt(std::max(0.0, v));
}
}  // namespace

std::vector<ManualValue> manual_form(const FitResult& r) {
  const Covariance c{r};
  std::vector<ManualValue> out;
  for (Param q : fittable()) {
    const double x = get(r.law, q);
    if (q.spec().given == model::Given::ratio_to_k1)
      out.push_back({q, x / r.law.k1, ratio_sd(c, q, x, r.law.k1)});
    else
      out.push_back({q, x, c.sd(q)});
  }
  return out;
}

}  // namespace luding::fit
