#include "exports_mix.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace luding::dem {

namespace {
std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

bool close(double x, double y) { return x == y || std::fabs(x - y) <= 1e-9 * std::max(std::fabs(x), std::fabs(y)); }

std::string pair_name(const PairExport& p) {
  return "pair \"" + p.name + "\" (types [" + std::to_string(p.i) + ", " + std::to_string(p.j) + "])";
}
}  // namespace

double yade_reduced(double a, double b) {
  double s = (a != 0.0 ? 1.0 / a : 0.0) + (b != 0.0 ? 1.0 / b : 0.0);
  s = s != 0.0 ? 1.0 / s : 0.0;
  return 2.0 * s;
}

double yade_reduced_other(double known, double c) {
  if (known == 0.0) return c / 2.0;  // reduced(0, b) = 2b
  if (c == 2.0 * known) return 0.0;   // reduced(a, 0) = 2a
  if (c == 0.0 || !(2.0 * known > c)) return NAN;  // reduced(a, b) ∈ (0, 2a) for a, b > 0
  return known * c / (2.0 * known - c);
}

double min_other(double known, double c) { return c < known ? c : c == known ? known : NAN; }

std::map<int, double> solve_types(const MixedParameter& p, const std::vector<PairExport>& pairs, int n,
                                  const std::string& code) {
  std::map<int, double> v;
  for (const PairExport& q : pairs)
    if (q.i == q.j) v[q.i] = p.self(q);
  for (bool more = true; more;) {
    more = false;
    for (const PairExport& q : pairs) {
      if (q.i == q.j || v.count(q.i) == v.count(q.j)) continue;
      const bool known_i = v.count(q.i) > 0;
      const double x = p.other(q, v.at(known_i ? q.i : q.j), known_i);
      if (!std::isfinite(x))
        throw std::invalid_argument(code + " cannot represent " + pair_name(q) + ": its " + p.name + " = " +
                                    num(p.target(q)) + " is out of reach of " + p.rule + " with type " +
                                    std::to_string(known_i ? q.i : q.j) + "'s " + num(v.at(known_i ? q.i : q.j)) +
                                    "; export to liggghts-luding or mercurydpm (per-pair values)");
      v[known_i ? q.j : q.i] = x;
      more = true;
    }
  }
  for (int t = 1; t <= n; ++t)
    if (!v.count(t)) throw std::invalid_argument(code + ": no pair gives type " + std::to_string(t) + "'s " + p.name);
  for (const PairExport& q : pairs) {
    const double m = p.mix(q, v.at(q.i), v.at(q.j)), want = p.target(q);
    if (!close(m, want))
      throw std::invalid_argument(code + " cannot represent " + pair_name(q) + ": its " + p.name + " = " + num(want) +
                                  ", but " + p.rule + " of types " + std::to_string(q.i) + " and " + std::to_string(q.j) +
                                  " (fixed by their other pairs) gives " + num(m) +
                                  "; export to liggghts-luding or mercurydpm (per-pair values), or drop that pair");
  }
  return v;
}

}  // namespace luding::dem
