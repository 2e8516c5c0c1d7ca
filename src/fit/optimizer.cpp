#include "optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "fit/nlopt_stage.hpp"

namespace luding::fit {

namespace {

using detail::distinct_candidates;
using detail::halton;
using detail::Stage;

struct Start {
  std::string origin;
  std::vector<double> u;
};

bool met_tolerance(const std::string& s) {
  return s == "xtol_reached" || s == "ftol_reached" || s == "success" || s == "roundoff_limited";
}

class Driver {
 public:
  Driver(Evaluator& e, const OptimizerOptions& o) : e_(e), o_(o), pipe_(detail::parse_pipeline(o.algorithm)) {
    t_.eval = &e_;
    t_.progress = [this] {
      if (o_.progress) o_.progress({stage_name_, e_.evaluations(), e_.best_objective()});
    };
    start_evals_ = e_.evaluations();
    budget_ = o.max_evaluations > 0 ? o.max_evaluations : default_budget(e.size(), count(true), count(false));
    s_.algorithm = o.algorithm == "auto" ? auto_algorithm() : o.algorithm;
  }

  OptimizerSummary run() {
    t0_ = std::chrono::steady_clock::now();
    std::vector<std::pair<double, std::vector<double>>> global_points;
    if (!pipe_.global.empty() && !o_.skip_global) global_stage(global_points, o_.seed);
    if (!pipe_.local.empty()) {
      const long reserve = o_.repolish ? std::lround(o_.repolish_share * remaining()) : 0;
      local_starts(starts(global_points), reserve);
      restarts(reserve, o_.restarts);
      agreement_restarts(reserve);
      global_rounds(reserve);
      if (extend()) {  // χ² restarts as long as the extended budget lasts, then agreement ones
        restarts(reserve, std::numeric_limits<int>::max());
        agreement_restarts(reserve);
      }
      if (o_.repolish && e_.has_best()) repolish();
    }
    if (e_.has_best() && remaining() > 0) snap_to_bounds();
    finish();
    s_.seconds = elapsed();
    s_.timed_out = o_.max_seconds > 0.0 && s_.seconds >= o_.max_seconds;
    return s_;
  }

 private:
  long remaining() const {
    if (o_.max_seconds > 0.0 && elapsed() >= o_.max_seconds) return 0;
    return budget_ - (e_.evaluations() - start_evals_);
  }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  std::size_t count(bool collision) const {
    std::size_t k = 0;
    for (const auto& r : e_.problem().residuals) k += (r->datum().abscissa_kind == Abscissa::velocity) == collision;
    return k;
  }

  // The default budget, spent, left an implausible χ² or a lone best minimum: on the randomly
  // drawn six-parameter truths of the recovery study (docs/fit.md) 16 % of the fits ended in a
  // wrong basin after 9000 evaluations and none after 20000. The budget grows once, so that the
  // restarts and agreement restarts can go on where they stopped.
  // Only when the extension's nominal cost (budget × (factor − 1) × Σ Residual::nominal_seconds,
  // a cost model, so the decision does not depend on the machine or a sanitizer build) stays within
  // extend_cpu_seconds: a dt-aware DEM fit (~1 ms per evaluation) is not tripled.
  bool extend() {
    if (o_.max_evaluations > 0 || o_.extend_factor <= 1.0 || (!poor() && agreed())) return false;
    if (double(budget_) * (o_.extend_factor - 1.0) * nominal_per_eval() > o_.extend_cpu_seconds) return false;
    budget_ = std::lround(o_.extend_factor * double(budget_));
    s_.extended = true;
    return true;
  }

  // χ² far above its degrees of freedom: the search missed the basin.
  int dof() const { return std::max(1, int(e_.problem().residuals.size()) - int(e_.size())); }
  bool poor() const {
    const double n = dof();
    return !e_.has_best() || e_.best_objective() > n + 4.0 * std::sqrt(2.0 * n) + 1.0;
  }

  // Two local searches from different starts ended at the best objective (Δχ² ≤ 0.01 + 1e-6 χ²).
  // Two independent global rounds (the first stage's chain from its best, "global_best", and the
  // "round_k" chains) ended at the best objective: with an implausible χ² only that confirms it
  // (chains from one global stage share its attractor: docs/fit.md Optimizer step 9).
  bool rounds_agreed() const {
    const double tol = 0.01 + 1e-6 * std::fabs(e_.best_objective());
    return std::count_if(s_.minima.begin(), s_.minima.end(), [&](const LocalMinimum& m) {
             return (m.origin == "global_best" || m.origin.rfind("round_", 0) == 0) &&
                    m.objective <= e_.best_objective() + tol;
           }) >= 2;
  }

  bool agreed() const {
    const double tol = 0.01 + 1e-6 * std::fabs(e_.best_objective());
    return std::count_if(s_.minima.begin(), s_.minima.end(),
                         [&](const LocalMinimum& m) { return m.objective <= e_.best_objective() + tol; }) >= 2;
  }

  // Until two independent minima agree, more local searches from Halton points (after the χ²
  // restarts), as the budget allows: a lone best minimum may be a lucky or an unlucky one.
  void agreement_restarts(long reserve) {
    const long each = std::max<long>(100, 60 * static_cast<long>(e_.size() + 1));
    for (int k = 0; k < o_.agree_restarts && !agreed() && remaining() - reserve >= each / 2; ++k, ++agree_k_) {
      const unsigned long index = 1001 + 37ul * o_.seed + static_cast<unsigned long>(agree_k_);
      chain({"agree_" + std::to_string(agree_k_ + 1), halton(e_.size(), index)},
            std::min(each * 2, remaining() - reserve));
    }
  }

  StageReport stage(const Stage& st, const std::vector<double>& u, long budget, double xtol,
                    const std::string& origin, unsigned seed = 0) {
    t_.seconds_left = o_.max_seconds > 0.0 ? std::max(1e-3, o_.max_seconds - elapsed()) : 0.0;
    stage_name_ =
        std::string(st.global ? "global " : "local ") + st.nlopt_name + (origin.empty() ? "" : " from " + origin);
    OptimizerOptions o = o_;
    if (seed != 0) o.seed = seed;
    StageReport r = detail::run_stage(e_, st, u, budget, xtol, o, t_);
    r.origin = origin;
    s_.stages.push_back(r);
    return r;
  }

  void global_stage(std::vector<std::pair<double, std::vector<double>>>& points, unsigned seed,
                    const std::string& origin = "") {
    t_.record = &points;
    const long budget = pipe_.local.empty() ? remaining() : std::lround(o_.global_fraction * remaining());
    stage(pipe_.global[0], e_.start(), budget, 0.0, origin, seed);
    t_.record = nullptr;
    ++s_.global_rounds;
  }

  // Independent global rounds (default budget only): while χ² is implausible or no two minima
  // agree, a global stage with another seed and a local chain from its own best point, each round
  // with the initial budget, if that costs at most extend_cpu_seconds by the cost model. A strong
  // attractor can catch every chain of one global stage (the glass beads of docs/fit.md: 33
  // chains of seed 1 ended at χ² = 183.9 where seeds 2 and 3 find 30.3).
  void global_rounds(long reserve) {
    if (pipe_.global.empty() || o_.skip_global || o_.max_evaluations > 0) return;
    const long round = budget_;
    for (int k = 1; k < o_.global_rounds && (poor() ? !rounds_agreed() : !agreed()); ++k) {
      if (double(round) * nominal_per_eval() > o_.extend_cpu_seconds) return;
      budget_ += round;
      std::vector<std::pair<double, std::vector<double>>> points;
      const std::string origin = "round_" + std::to_string(k + 1);
      global_stage(points, o_.seed + 7919u * unsigned(k), origin);
      const auto best = std::min_element(points.begin(), points.end(),
                                         [](const auto& a, const auto& b) { return a.first < b.first; });
      if (best != points.end()) chain({origin, best->second}, remaining() - reserve);
    }
  }

  double nominal_per_eval() const {
    double per_eval = 0.0;
    for (const auto& r : e_.problem().residuals) per_eval += r->nominal_seconds();
    return per_eval;
  }

  // The global best, the given start, then distinct good points of the global stage.
  std::vector<Start> starts(const std::vector<std::pair<double, std::vector<double>>>& points) const {
    std::vector<Start> out;
    if (!o_.basins.empty()) {  // multi-fidelity: the cheap model's basins, then this model's global best
      for (const auto& b : o_.basins) out.push_back({b.origin, b.u});
      if (!pipe_.global.empty() && !o_.skip_global && e_.has_best()) out.push_back({"global_best", e_.best_u()});
      return out;
    }
    if (!pipe_.global.empty() && e_.has_best()) out.push_back({"global_best", e_.best_u()});
    out.push_back({"start", e_.start()});
    std::vector<std::vector<double>> taken;
    for (const auto& st : out) taken.push_back(st.u);
    const int want = std::max(0, o_.starts - static_cast<int>(out.size()));
    int k = 2;
    for (auto& u : distinct_candidates(points, taken, static_cast<std::size_t>(want)))
      out.push_back({"candidate_" + std::to_string(k++), u});
    if (out.size() > static_cast<std::size_t>(std::max(1, o_.starts))) out.resize(std::max(1, o_.starts));
    return out;
  }

  // The local stages in sequence from u, within `budget` evaluations.
  void chain(const Start& from, long budget) {
    const long stop_at = (budget_ - remaining()) + budget;
    std::vector<double> u = from.u;
    const bool basin = std::any_of(o_.basins.begin(), o_.basins.end(), [&](const auto& b) { return b.origin == from.origin; });
    for (std::size_t a = basin ? pipe_.local.size() - 1 : 0; a < pipe_.local.size(); ++a) {
      const long left = stop_at - (budget_ - remaining());
      if (left <= 0) break;
      const double xtol = a + 1 == pipe_.local.size() ? o_.xtol : o_.polish_xtol;
      u = stage(pipe_.local[a], u, left, xtol, from.origin).u;
    }
    s_.minima.push_back({from.origin, u, e_.evaluate(u).objective});
  }

  void local_starts(const std::vector<Start>& starts, long reserve) {
    for (std::size_t i = 0; i < starts.size() && remaining() > reserve; ++i) {
      const bool primary = i == 0 && starts.size() > 1 && o_.basins.empty();
      const double share = primary ? o_.primary_share : 1.0 / double(starts.size() - i);
      chain(starts[i], std::lround(share * double(remaining() - reserve)));
    }
  }

  // While the best fit is implausibly poor (χ² far above its degrees of freedom: the global
  // stage missed the basin), more local searches from Halton points, as the budget allows.
  // After the budget extension every other one is a basin hop instead: the best point moved by up
  // to ±0.2 per coordinate (a Halton offset), since the wrong basins left over lie near the best
  // one along the kp–φf valley (factors 2–5, i.e. 0.1–0.2 in u; docs/fit.md "Recovery study").
  void restarts(long reserve, int count) {
    const long each = std::max<long>(100, 60 * static_cast<long>(e_.size() + 1));
    for (int k = 0; k < count && remaining() - reserve >= each / 2 && poor(); ++k, ++restart_k_) {
      const unsigned long index = 1 + 37ul * o_.seed + static_cast<unsigned long>(restart_k_);
      std::vector<double> u = halton(e_.size(), index);
      const bool hop = s_.extended && e_.has_best() && k % 2 == 1;
      if (hop)
        for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::clamp(e_.best_u()[i] + 0.4 * (u[i] - 0.5), 0.0, 1.0);
      chain({(hop ? "hop_" : "restart_") + std::to_string(restart_k_ + 1), u},
            std::min(2 * each, remaining() - reserve));
    }
  }

  // From the best point, a fresh Nelder–Mead simplex (it steps across the kinks where a datum
  // starts or stops sticking, which can stall a quadratic model), then the last local stage.
  void repolish() {
    std::vector<double> u = e_.best_u();
    const Stage& nm = detail::stage_named("neldermead");
    for (const Stage* st : std::initializer_list<const Stage*>{&nm, &pipe_.local.back()}) {
      if (remaining() <= 1) return;  // one evaluation stays for snap_to_bounds
      u = stage(*st, u, remaining() - 1, st == &nm ? o_.polish_xtol : o_.xtol, "repolish").u;
    }
  }

  // Coordinates within 1e-8 of a bound are tried on it (kc = 0 exactly when the data are
  // cohesionless); the evaluator keeps the point only if it is at least as good.
  void snap_to_bounds() {
    std::vector<double> u = e_.best_u();
    bool moved = false;
    for (double& x : u) {
      if (x > 0.0 && x < 1e-8) x = 0.0, moved = true;
      if (x < 1.0 && x > 1.0 - 1e-8) x = 1.0, moved = true;
    }
    if (!moved) return;
    e_.objective(u, true);
    t_.progress();
  }

  // Converged: a local stage that met its tolerance ended at the best objective (to 1e-9
  // relative), so the best point is a confirmed local minimum; the status is that stage's.
  void finish() {
    s_.evaluations = e_.evaluations() - start_evals_;
    s_.max_evaluations = budget_;
    s_.agreed = agreed();
    s_.rounds_agreed = rounds_agreed();
    if (e_.has_best()) {
      s_.u_best = e_.best_u();
      s_.objective = e_.best_objective();
    }
    const double tol = 1e-9 * (1.0 + std::fabs(s_.objective)) + o_.confirm_tolerance;
    const StageReport *confirmed = nullptr, *lowest = nullptr;
    for (const auto& st : s_.stages) {
      if (st.role != "local") continue;
      if (e_.has_best() && met_tolerance(st.status) && st.objective <= s_.objective + tol) confirmed = &st;
      if (!lowest || st.objective <= lowest->objective) lowest = &st;
    }
    const StageReport* pick = confirmed ? confirmed : lowest ? lowest : s_.stages.empty() ? nullptr : &s_.stages.back();
    if (pick) s_.status = pick->status;
    s_.converged = confirmed != nullptr;
    if (!s_.converged)
      s_.not_converged = "no local stage met its tolerance at the best point (status " + s_.status + ")";
    else if (poor()) {  // an implausible minimum: no search can tell a missed basin from bad data
      s_.converged = false;
      s_.not_converged = "chi^2 = " + std::to_string(s_.objective) + " is implausibly high for " +
                         std::to_string(dof()) + " degrees of freedom (" + std::to_string(s_.global_rounds) +
                         " independent global searches" + (s_.rounds_agreed ? ", two of them ended there" : "") +
                         "): either the global minimum lies elsewhere or the data or sigmas do not fit the law "
                         "(see the poor fit warning)";
    }
  }

  Evaluator& e_;
  const OptimizerOptions& o_;
  detail::Pipeline pipe_;
  detail::Trampoline t_;
  OptimizerSummary s_;
  std::string stage_name_;
  long start_evals_ = 0;
  long budget_ = 0;
  int restart_k_ = 0, agree_k_ = 0;  // restarts so far: the next Halton index
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

OptimizerSummary minimize(Evaluator& e, const OptimizerOptions& o) { return Driver(e, o).run(); }

}  // namespace luding::fit
