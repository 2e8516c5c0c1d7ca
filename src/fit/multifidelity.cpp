#include "multifidelity.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

namespace luding::fit {

namespace {
double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}
}  // namespace

Problem continuum_problem(const Problem& p) {
  Problem c = p;
  c.residuals = p.continuum;
  for (const auto& r : p.residuals)  // the Hertz prior (fit/material.cpp) belongs to both
    if (r->datum().target == Quantity::prior) c.residuals.push_back(r);
  c.continuum.clear();
  c.threads = 1;  // a continuum datum is µs: threads would only wait
  return c;
}

ContinuumBasins continuum_basins(const Problem& p, const OptimizerOptions& o, std::size_t max_basins) {
  ContinuumBasins out;
  OptimizerOptions oc = o;
  oc.max_evaluations = 0;  // the user's budget is the replay's; the continuum is cheap
  oc.basins.clear();
  oc.skip_global = false;
  if (o.progress) oc.progress = [&](const Progress& pr) { o.progress({"continuum " + pr.stage, pr.evaluations, pr.best}); };
  try {
    Evaluator e(continuum_problem(p));
    e.tolerate_failures(true);  // an engine limit at a corner is an infeasible point, as in the replay search
    const OptimizerSummary s = minimize(e, oc);
    out.evaluations = s.evaluations;
    out.agreed = s.rounds_agreed;
    std::vector<LocalMinimum> minima = s.minima;
    if (!s.u_best.empty()) minima.push_back({"best", s.u_best, s.objective});
    std::stable_sort(minima.begin(), minima.end(), [](const auto& a, const auto& b) { return a.objective < b.objective; });
    // Distinct: ∞-norm > 0.05 in the unit cube from every basin kept (one basin, one polish).
    for (const auto& m : minima) {
      if (out.basins.size() >= max_basins || !std::isfinite(m.objective)) break;
      if (std::all_of(out.basins.begin(), out.basins.end(), [&](const auto& b) { return distance(b.u, m.u) > 0.05; }))
        out.basins.push_back({"continuum_" + std::to_string(out.basins.size() + 1), m.u, m.objective});
    }
  } catch (const std::exception& ex) {  // the replay search still runs, from its own global stage
    out.error = ex.what();
    out.basins.clear();
  }
  return out;
}

long replay_budget(const Evaluator& e, double seconds, long floor, double scale) {
  double per_eval = 0.0;
  std::size_t collisions = 0;
  for (const auto& r : e.problem().residuals) {
    per_eval += r->nominal_seconds();
    collisions += r->datum().abscissa_kind == Abscissa::velocity;
  }
  const long by_default = default_budget(e.size(), collisions, e.problem().residuals.size() - collisions);
  per_eval *= scale;
  if (!(per_eval > 0.0)) return by_default;
  return std::clamp<long>(std::lround(seconds / per_eval), std::min<long>(floor, by_default), by_default);
}

OptimizerOptions replay_options(const Evaluator& e, const OptimizerOptions& o, const ContinuumBasins& c) {
  OptimizerOptions r = o;
  r.basins = c.basins;
  // The nominal 5 µs per replay phase is for ~50 steps; scaled by the steps per contact at the
  // continuum's best basin (bounded by ReplayWork::max_steps, fit.cpp).
  double scale = 1.0;
  const ReplayWork& w = e.problem().replay_work;
  if (!c.basins.empty() && w.m_eff > 0.0) {
    const model::LawParams law = e.law(c.basins.front().u);
    scale = std::max(1.0, std::min(w.steps(law.k1, law.kp), w.max_steps) / 50.0);
  }
  if (r.max_evaluations == 0) r.max_evaluations = replay_budget(e, 1.5, 1000, scale);
  if (!c.basins.empty()) {
    r.global_fraction = 0.25;  // the replay's own global stage: a check beside the basins
    r.restarts = 0;            // the continuum search did the global work
    r.agree_restarts = 0;
    r.repolish_share = 0.3;    // the basins start close: the final polish needs the budget more
  }
  r.extend_factor = 1.0;
  r.global_rounds = 1;
  r.confirm_tolerance = 0.01;
  return r;
}

std::vector<Basin> basin_report(const Evaluator& e, const OptimizerSummary& s, const ContinuumBasins& c) {
  std::vector<Basin> out;
  for (const auto& m : s.minima) {
    const auto b = std::find_if(c.basins.begin(), c.basins.end(), [&](const auto& x) { return x.origin == m.origin; });
    if (b == c.basins.end() && m.origin != "global_best") continue;
    out.push_back({b == c.basins.end() ? "replay_global" : m.origin, e.physical(m.u),
                   b == c.basins.end() ? NAN : b->objective, m.objective});
  }
  return out;
}

}  // namespace luding::fit
