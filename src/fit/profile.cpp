#include "profile.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>

namespace luding::fit {

namespace {

struct Context {
  const Evaluator& e;
  std::vector<double> u0;
  double chi0 = 0.0;  // objective at the optimum
  double s = 1.0;     // Δχ² of 1σ
  long evals = 0, budget = 0;
  std::vector<double> lower_u;  // the best point below chi0 seen (a profile excursion found it)
  double lower = 0.0;           // its objective (chi0 − tolerance until one is found)
};

// Every profile evaluation: a feasible point below the optimum is kept (fit.cpp restarts the
// polish from it, docs/fit.md "Intervals").
double probe(Context& c, const std::vector<double>& w) {
  const Point pt = c.e.evaluate(w);
  if (pt.violation == 0.0 && pt.objective < c.lower) c.lower = pt.objective, c.lower_u = w;
  return pt.objective;
}

struct Inner {
  Context* c;
  std::size_t fixed;
  std::vector<double> w;  // the full point; the others are the optimizer's x
  std::exception_ptr error;
  nlopt::opt* opt = nullptr;
};

std::vector<double> full(const Inner& in, const std::vector<double>& x) {
  std::vector<double> w = in.w;
  for (std::size_t k = 0, j = 0; j < w.size(); ++j)
    if (j != in.fixed) w[j] = x[k++];
  return w;
}

double inner_objective(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto* in = static_cast<Inner*>(data);
  if (in->error) return HUGE_VAL;
  try {
    ++in->c->evals;
    const double f = probe(*in->c, full(*in, x));
    return std::isfinite(f) ? f : HUGE_VAL;
  } catch (...) {  // never across NLopt's C callback: stored, stopped, rethrown below
    in->error = std::current_exception();
    in->opt->force_stop();
    return HUGE_VAL;
  }
}

// P(t) = min over the other coordinates of the objective with u_i = t, minus the optimum's;
// warm-started from (and updating) w. BOBYQA to 1e-6 in u.
double profile_at(Context& c, std::size_t i, double t, std::vector<double>& w) {
  w[i] = t;
  const auto n = static_cast<unsigned>(w.size());
  if (n == 1) {
    ++c.evals;
    return probe(c, w) - c.chi0;
  }
  Inner in{&c, i, w, nullptr, nullptr};
  nlopt::opt opt(nlopt::LN_BOBYQA, n - 1);
  in.opt = &opt;
  opt.set_lower_bounds(std::vector<double>(n - 1, 0.0));
  opt.set_upper_bounds(std::vector<double>(n - 1, 1.0));
  opt.set_xtol_abs(1e-6);
  opt.set_initial_step(0.01);
  opt.set_maxeval(static_cast<int>(std::max<long>(10, std::min<long>(20 * n + 40, c.budget - c.evals))));
  opt.set_min_objective(inner_objective, &in);
  std::vector<double> x;
  for (std::size_t j = 0; j < w.size(); ++j)
    if (j != i) x.push_back(std::clamp(w[j], 0.0, 1.0));
  double f = HUGE_VAL;
  try {
    opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const nlopt::forced_stop&) {
  } catch (const std::runtime_error&) {
  }
  if (in.error) std::rethrow_exception(in.error);
  for (double& v : x) v = std::clamp(v, 0.0, 1.0);
  w = full(in, x);
  return probe(c, w) - c.chi0;
}

// The u_i on side dir (±1) where P = delta: expand from `from` (P < delta there) by doubling
// steps, then regula falsi (Illinois) to 1e-3 of the bracket; the bound when P stays below.
double side(Context& c, std::size_t i, int dir, double delta, double from, double p_from, double step,
            std::vector<double>& w, bool& at_bound) {
  double a = from, pa = p_from, b = from, pb = pa;
  for (int k = 0; k < 12; ++k) {
    b = std::clamp(a + dir * step, 0.0, 1.0);
    pb = profile_at(c, i, b, w);
    if (pb >= delta) break;
    if (b == 0.0 || b == 1.0 || c.evals >= c.budget) return at_bound = (b == 0.0 || b == 1.0), b;
    a = b, pa = pb, step *= 2.0;
  }
  for (int k = 0, last = 0; k < 8 && std::fabs(b - a) > 1e-3 * step && c.evals < c.budget; ++k) {
    const double t = a + (delta - pa) * (b - a) / (pb - pa);
    const double pt = profile_at(c, i, t, w);
    if (pt < delta)
      a = t, pa = pt, pb = last == -1 ? delta + (pb - delta) / 2 : pb, last = -1;
    else
      b = t, pb = pt, pa = last == 1 ? delta + (pa - delta) / 2 : pa, last = 1;
  }
  return a + (delta - pa) * (b - a) / (pb - pa);
}

}  // namespace

namespace {

// Why the linearised interval of parameter i cannot be trusted ("" when it can): a bound within
// 2σ, no determined σ, a near-degenerate direction, or χ² at the linear 1σ or 2σ point of the
// profile direction δ = C e_i / √C_ii (predicted Δχ² = s, 4 s) off by more than the ratio.
std::string reason(Context& c, const Uncertainty& unc, std::size_t i, const ProfileOptions& o) {
  const auto& co = c.e.coordinates();
  const std::size_t n = c.u0.size();
  if (!std::isfinite(unc.std[i])) return "degenerate";
  const double su = unc.std[i] / std::fabs(co[i].dx_du(c.u0[i]));
  if (c.u0[i] - 2 * su < 0.0 || c.u0[i] + 2 * su > 1.0) return "bound";
  for (std::size_t j = 0; j < n; ++j)
    if (j != i && std::fabs(unc.correlation[i][j]) > 0.99) return "degenerate";
  // At 1σ and at 2σ (the level the 2σ interval is read at: a valley that bends or a second
  // basin beyond 1σ shows there first; the recovery study in docs/fit.md).
  for (const auto& [k, tol] : {std::pair{1, o.nonlinear_ratio}, std::pair{2, o.nonlinear_ratio_2sigma}})
    for (int dir : {-1, 1}) {
      std::vector<double> w = c.u0;
      for (std::size_t j = 0; j < n; ++j)
        w[j] +=
            k * dir * unc.covariance[j][i] / std::fabs(co[j].dx_du(c.u0[j])) / (su * std::fabs(co[i].dx_du(c.u0[i])));
      if (std::any_of(w.begin(), w.end(), [](double x) { return x < 0.0 || x > 1.0; })) return "bound";
      ++c.evals;
      const double ratio = (probe(c, w) - c.chi0) / (k * k * c.s);
      if (!(ratio < tol && ratio > 1.0 / tol)) return "non-linear";
    }
  return "";
}

Interval linearised(double x, double sd) {
  return {IntervalKind::linearised, "", x - sd, x + sd, x - 2 * sd, x + 2 * sd, false, false};
}

// Both sides at Δχ² = s, then on to 4 s (2σ) from there.
Interval profile(Context& c, std::size_t i, const Uncertainty& unc, const std::string& why) {
  const Coordinate& co = c.e.coordinates()[i];
  const double su = std::isfinite(unc.std[i]) ? unc.std[i] / std::fabs(co.dx_du(c.u0[i])) : 0.05;
  Interval r{IntervalKind::profile, why, NAN, NAN, NAN, NAN, false, false};
  for (int dir : {-1, 1}) {
    std::vector<double> w = c.u0;
    bool b1 = false, b2 = false;
    const double t1 = side(c, i, dir, c.s, c.u0[i], 0.0, std::clamp(su, 1e-4, 0.25), w, b1);
    const double t2 = b1 ? t1 : side(c, i, dir, 4 * c.s, t1, c.s, std::max(std::fabs(t1 - c.u0[i]), 1e-4), w, b2);
    (dir < 0 ? r.lo : r.hi) = co.to_physical(t1);
    (dir < 0 ? r.lo_2sigma : r.hi_2sigma) = co.to_physical(t2);
    (dir < 0 ? r.lo_at_bound : r.hi_at_bound) = b1 || b2;
  }
  return r;
}

}  // namespace

Profiles intervals(const Evaluator& e, const std::vector<double>& u, const Uncertainty& unc, const ProfileOptions& o) {
  const double chi0 = e.evaluate(u).objective;
  Context c{e, u, chi0, unc.scaled ? std::max(unc.reduced_chi2, 1e-6) : 1.0, 0, o.max_evaluations, {},
            chi0 - 1e-6 - 1e-9 * std::fabs(chi0)};
  Profiles out;
  const auto x = e.physical(u);
  for (std::size_t i = 0; i < u.size(); ++i) {
    const std::string why = c.evals < c.budget ? reason(c, unc, i, o) : "";
    if (why.empty()) {
      out.intervals.push_back(linearised(x[i], unc.std[i]));
      if (c.evals >= c.budget) out.intervals.back().reason = "profile budget used up";
      if (!std::isfinite(unc.std[i])) out.intervals.back().kind = IntervalKind::undetermined;  // nothing to report
      continue;
    }
    out.intervals.push_back(profile(c, i, unc, why));
  }
  out.evaluations = c.evals;
  if (!c.lower_u.empty()) out.lower_u = c.lower_u, out.lower_objective = c.lower;
  return out;
}

}  // namespace luding::fit
