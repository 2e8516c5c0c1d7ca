// Analysis of the work-precision results: per-method aggregates, the equal-accuracy comparison
// with Verlet, the recommended default stepper / tolerance, the spread of the cost grid.
#include <algorithm>
#include <cmath>
#include <map>

#include "results.hpp"

namespace luding::bench {

namespace {

std::vector<Aggregate> aggregate(const std::vector<CaseResult>& cases, bool cpu) {
  std::map<std::pair<std::string, double>, Aggregate> by;
  std::vector<std::pair<std::string, double>> order;
  int head_on = 0;
  for (const CaseResult& cr : cases) {
    head_on += cr.c.head_on;
    for (const Point& p : cr.points) {
      const auto k = std::make_pair(p.run.method, p.run.param);
      if (!by.count(k)) order.push_back(k), by[k] = Aggregate{p.run.method, p.run.param};
      Aggregate& a = by[k];
      if (!p.ok()) {
        if (p.failure.rfind("skipped", 0) != 0) ++a.failures;
        continue;
      }
      if (!cr.c.head_on) {
        a.err_oblique = p.err.combined;
        a.time_oblique = p.time.cost(cpu);
        continue;
      }
      ++a.cases;
      a.time_mean += p.time.cost(cpu);
      a.time_max = std::max(a.time_max, p.time.cost(cpu));
      // The exact solver is its own reference: its error is the one against the closed forms.
      const Errors& e = p.run.method == "exact" ? cr.exact_vs_closed : p.err;
      a.err_max = std::max(a.err_max, e.combined);
      a.err_e_max = std::max(a.err_e_max, e.e);
    }
  }
  std::vector<Aggregate> out;
  for (const auto& k : order) {
    Aggregate a = by[k];
    a.complete = a.cases == head_on;
    if (a.cases > 0) a.time_mean /= a.cases;
    out.push_back(a);
  }
  return out;
}

// Verlet's cost at error `target` on one case: log-log interpolation between the bracketing N,
// or extrapolation along the last two points when even the finest N misses it.
void verlet_at(const CaseResult& cr, EqualAccuracy& q, bool cpu) {
  std::vector<const Point*> v;
  for (const Point& p : cr.points)
    if (p.run.method == "verlet" && p.ok() && p.err.combined > 0.0) v.push_back(&p);
  if (v.size() < 2) return;
  std::size_t i = 1;
  while (i + 1 < v.size() && v[i]->err.combined > q.target) ++i;
  const Point &a = *v[i - 1], &b = *v[i];
  const double s =
      (std::log(q.target) - std::log(a.err.combined)) / (std::log(b.err.combined) - std::log(a.err.combined));
  q.verlet_extrapolated = b.err.combined > q.target;
  q.verlet_n = std::exp(std::log(a.run.param) + s * (std::log(b.run.param) - std::log(a.run.param)));
  q.verlet_time = std::exp(std::log(a.time.cost(cpu)) + s * (std::log(b.time.cost(cpu)) - std::log(a.time.cost(cpu))));
}

EqualAccuracy equal_accuracy(const CaseResult& cr, double target, bool cpu) {
  EqualAccuracy q;
  q.case_name = cr.c.name;
  q.target = target;
  for (const Point& p : cr.points) {
    if (!p.ok() || p.run.method == "verlet" || p.run.method == "exact" || p.err.combined > target) continue;
    if (q.gsl_time == 0.0 || p.time.cost(cpu) < q.gsl_time)
      q.gsl_time = p.time.cost(cpu), q.gsl_method = p.run.method, q.gsl_tol = p.run.param;
  }
  verlet_at(cr, q, cpu);
  if (q.gsl_time > 0.0) q.ratio = q.verlet_time / q.gsl_time;
  return q;
}

// Per stepper, the cheapest tolerance that is safe for `target`: it and every tighter tolerance
// that ran have a combined error ≤ target on every case (oblique included), so an accidentally
// lucky loose tolerance is not chosen. The recommended stepper is the cheapest of those.
Recommendation recommend(const std::vector<Aggregate>& agg, double target) {
  Recommendation r;
  r.target = target;
  std::map<std::string, std::vector<const Aggregate*>> by;  // GSL points per stepper
  for (const Aggregate& a : agg)
    if (a.method != "exact" && a.method != "verlet") by[a.method].push_back(&a);
  for (auto& [m, v] : by) {
    std::sort(v.begin(), v.end(), [](auto a, auto b) { return a->param < b->param; });  // tight first
    bool safe = true;
    std::pair<double, double> best{0.0, 0.0};
    for (const Aggregate* a : v) {
      const bool meets =
          a->complete && a->failures == 0 && a->err_oblique >= 0.0 && std::max(a->err_max, a->err_oblique) <= target;
      if (a->complete && !meets) safe = false;
      if (safe && meets && (best.second == 0.0 || a->time_mean < best.second)) best = {a->param, a->time_mean};
    }
    if (best.second == 0.0) continue;
    r.per_stepper.push_back({m, best});
    if (r.stepper.empty() || best.second < r.time_mean)
      r.stepper = m, r.rel_tol = best.first, r.time_mean = best.second;
  }
  return r;
}

const Point* find(const CaseResult& cr, const std::string& method, double param) {
  for (const Point& p : cr.points)
    if (p.run.method == method && p.ok() && std::fabs(p.run.param - param) <= 1e-9 * std::fabs(param)) return &p;
  return nullptr;
}

CaseCosts case_costs(const CaseResult& cr, bool cpu) {
  CaseCosts k;
  k.case_name = cr.c.name;
  if (const Point* p = find(cr, "exact", 0.0)) k.exact = p->time.cost(cpu);
  if (const Point* p = find(cr, "rk8pd", 1e-10))
    k.gsl = p->time.cost(cpu), k.gsl_err_e = p->err.e, k.gsl_err = p->err.combined;
  if (const Point* p = find(cr, "verlet", 50)) k.verlet50 = p->time.cost(cpu), k.verlet50_err = p->err.combined;
  return k;
}

double spread(const std::vector<GridPoint>& grid, const std::string& method, bool cpu) {
  double lo = INFINITY, hi = 0.0;
  for (const GridPoint& g : grid)
    if (g.method == method && g.point.ok())
      lo = std::min(lo, g.point.time.cost(cpu)), hi = std::max(hi, g.point.time.cost(cpu));
  return hi > 0.0 ? hi / lo : 0.0;
}

}  // namespace

Summary summarize(const std::vector<CaseResult>& cases, const std::vector<GridPoint>& grid, bool cpu) {
  Summary s;
  s.cpu_metric = cpu;
  s.aggregates = aggregate(cases, cpu);
  for (const CaseResult& cr : cases) {
    s.case_costs.push_back(case_costs(cr, cpu));
    if (cr.c.head_on) s.equal_accuracy.push_back(equal_accuracy(cr, 1e-8, cpu));
    if (cr.closed) s.exact_err_closed = std::max(s.exact_err_closed, cr.exact_vs_closed.combined);
  }
  for (double t : {1e-6, 1e-8, 1e-10, 1e-12}) s.recommendations.push_back(recommend(s.aggregates, t));
  s.grid_spread_exact = spread(grid, "exact", cpu);
  s.grid_spread_gsl = spread(grid, "rk8pd", cpu);
  s.grid_spread_verlet = spread(grid, "verlet", cpu);
  return s;
}

}  // namespace luding::bench
