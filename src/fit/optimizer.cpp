#include "optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>

namespace luding::fit {

std::string auto_algorithm() { return "crs2+bobyqa"; }

namespace {

struct Named { const char* name; const char* nlopt_name; nlopt::algorithm alg; bool global; };
constexpr Named algorithms[] = {
    {"direct_l", "GN_DIRECT_L", nlopt::GN_DIRECT_L, true},
    {"direct_l_rand", "GN_DIRECT_L_RAND", nlopt::GN_DIRECT_L_RAND, true},
    {"direct", "GN_DIRECT", nlopt::GN_DIRECT, true},
    {"crs2", "GN_CRS2_LM", nlopt::GN_CRS2_LM, true},
    {"mlsl_lds", "G_MLSL_LDS", nlopt::G_MLSL_LDS, true},
    {"isres", "GN_ISRES", nlopt::GN_ISRES, true},
    {"esch", "GN_ESCH", nlopt::GN_ESCH, true},
    {"sbplx", "LN_SBPLX", nlopt::LN_SBPLX, false},
    {"bobyqa", "LN_BOBYQA", nlopt::LN_BOBYQA, false},
    {"neldermead", "LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false},
    {"cobyla", "LN_COBYLA", nlopt::LN_COBYLA, false},
    {"praxis", "LN_PRAXIS", nlopt::LN_PRAXIS, false}};

struct Pipeline { std::vector<Named> global, local; };

Pipeline parse(const std::string& spec) {
  Pipeline p;
  std::stringstream in(spec == "auto" ? auto_algorithm() : spec);
  std::string token;
  std::string known;
  for (const Named& n : algorithms) known += std::string(known.empty() ? "" : ", ") + n.name;
  while (std::getline(in, token, '+')) {
    const auto* it = std::find_if(std::begin(algorithms), std::end(algorithms),
                                  [&](const Named& n) { return token == n.name; });
    if (it == std::end(algorithms))
      throw std::invalid_argument("optimizer.algorithm: unknown stage '" + token + "' (known: auto, " + known + ")");
    if (it->global && (!p.local.empty() || !p.global.empty()))
      throw std::invalid_argument("optimizer.algorithm: a global stage must come first, once: '" + spec + "'");
    (it->global ? p.global : p.local).push_back(*it);
  }
  if (p.global.empty() && p.local.empty())
    throw std::invalid_argument("optimizer.algorithm: empty");
  return p;
}

const char* status_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff_limited";
    case nlopt::FORCED_STOP: return "forced_stop";
    default: return "failure";
  }
}

// Carries the objective into NLopt's C callback; no exception crosses it (numerics.md).
struct Trampoline {
  Evaluator* eval = nullptr;
  nlopt::opt* opt = nullptr;
  std::exception_ptr error;
  std::vector<std::pair<double, std::vector<double>>>* record = nullptr;  // global stage points
  std::function<void()> progress;
};

double trampoline(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  auto* t = static_cast<Trampoline*>(data);
  if (t->error) return HUGE_VAL;
  try {
    const double f = t->eval->objective(x);
    if (t->record) t->record->emplace_back(f, x);
    if (t->progress) t->progress();
    return std::isfinite(f) ? f : HUGE_VAL;
  } catch (...) {
    t->error = std::current_exception();
    t->opt->force_stop();
    return HUGE_VAL;
  }
}

// One NLopt run on the unit cube; roundoff_limited and forced stops are statuses, not errors.
StageReport run_stage(Evaluator& e, const Named& alg, std::vector<double> u, long budget,
                      double xtol, const OptimizerOptions& o, Trampoline& t) {
  const std::size_t n = e.size();
  nlopt::opt opt(alg.alg, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(static_cast<int>(std::max<long>(budget, 1)));
  if (alg.alg == nlopt::G_MLSL_LDS) {
    nlopt::opt sub(nlopt::LN_SBPLX, static_cast<unsigned>(n));
    sub.set_xtol_abs(1e-6);
    opt.set_local_optimizer(sub);
  }
  if (!alg.global) {
    opt.set_xtol_abs(xtol);
    opt.set_initial_step(0.02);
  }
  if (alg.global) nlopt::srand(o.seed);
  t.opt = &opt;
  opt.set_min_objective(trampoline, &t);
  const long before = e.evaluations();
  StageReport r{alg.global ? "global" : "local", alg.nlopt_name, "", 0, "", 0.0, {}};
  double f = HUGE_VAL;
  nlopt::result res = nlopt::FAILURE;
  try {
    res = opt.optimize(u, f);
  } catch (const nlopt::roundoff_limited&) {
    res = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    res = nlopt::FORCED_STOP;
  } catch (const std::runtime_error&) {
    res = nlopt::FAILURE;
  }
  if (t.error) std::rethrow_exception(t.error);
  for (double& x : u) x = std::clamp(x, 0.0, 1.0);  // BOBYQA may step out by round-off
  r.evaluations = e.evaluations() - before;
  r.status = status_name(res);
  r.u = u;
  r.objective = e.evaluate(u).objective;
  return r;
}

// Good global points far apart (∞-norm > 0.1 in the unit cube) from each other and from `taken`.
std::vector<std::vector<double>> distinct_candidates(
    std::vector<std::pair<double, std::vector<double>>> pts, std::vector<std::vector<double>> taken,
    std::size_t want) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<double>> out;
  for (const auto& [f, u] : pts) {
    if (out.size() >= want) break;
    const bool far = std::all_of(taken.begin(), taken.end(), [&](const auto& v) {
      double d = 0.0;
      for (std::size_t i = 0; i < u.size(); ++i) d = std::max(d, std::fabs(u[i] - v[i]));
      return d > 0.1;
    });
    if (far && std::isfinite(f)) {
      out.push_back(u);
      taken.push_back(u);
    }
  }
  return out;
}

// Coordinates within 1e-8 of a bound are tried on it (kc = 0 exactly when the data are
// cohesionless); the evaluator keeps the point only if it is at least as good.
void snap_to_bounds(Evaluator& e, const std::function<void()>& progress) {
  std::vector<double> u = e.best_u();
  bool moved = false;
  for (double& x : u) {
    if (x > 0.0 && x < 1e-8) x = 0.0, moved = true;
    if (x < 1.0 && x > 1.0 - 1e-8) x = 1.0, moved = true;
  }
  if (!moved) return;
  e.objective(u, true);
  if (progress) progress();
}

bool met_tolerance(const std::string& s) {
  return s == "xtol_reached" || s == "ftol_reached" || s == "success" || s == "roundoff_limited";
}

}  // namespace

OptimizerSummary minimize(Evaluator& e, const OptimizerOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Pipeline pipe = parse(o.algorithm);
  OptimizerSummary s;
  s.algorithm = o.algorithm == "auto" ? auto_algorithm() : o.algorithm;
  std::string stage_name;
  Trampoline t;
  t.eval = &e;
  t.progress = [&] {
    if (o.progress) o.progress({stage_name, e.evaluations(), e.best_objective()});
  };
  const long start_evals = e.evaluations();
  auto remaining = [&] { return o.max_evaluations - (e.evaluations() - start_evals); };

  std::vector<std::pair<std::string, std::vector<double>>> starts;
  std::vector<std::pair<double, std::vector<double>>> global_points;
  if (!pipe.global.empty()) {
    stage_name = std::string("global ") + pipe.global[0].nlopt_name;
    t.record = &global_points;
    const long budget = pipe.local.empty() ? remaining() : std::lround(o.global_fraction * remaining());
    s.stages.push_back(run_stage(e, pipe.global[0], e.start(), budget, 0.0, o, t));
    t.record = nullptr;
    if (e.has_best()) starts.emplace_back("global_best", e.best_u());
  }
  starts.emplace_back("start", e.start());
  std::vector<std::vector<double>> taken;
  for (const auto& st : starts) taken.push_back(st.second);
  const std::size_t extra = static_cast<std::size_t>(std::max(0, o.starts - static_cast<int>(starts.size())));
  int k = 2;
  for (auto& u : distinct_candidates(global_points, taken, extra))
    starts.emplace_back("candidate_" + std::to_string(k++), u);
  if (starts.size() > static_cast<std::size_t>(std::max(1, o.starts))) starts.resize(std::max(1, o.starts));

  for (std::size_t i = 0; i < starts.size() && !pipe.local.empty() && remaining() > 0; ++i) {
    std::vector<double> u = starts[i].second;
    const double share = i == 0 && starts.size() > 1 ? o.primary_share : 1.0 / double(starts.size() - i);
    const long stop_at = o.max_evaluations - remaining() + std::lround(share * remaining());
    for (std::size_t a = 0; a < pipe.local.size(); ++a) {
      const Named& alg = pipe.local[a];
      const long budget = stop_at - (o.max_evaluations - remaining());
      if (budget <= 0) break;
      stage_name = std::string("local ") + alg.nlopt_name + " from " + starts[i].first;
      const double xtol = a + 1 == pipe.local.size() ? o.xtol : o.polish_xtol;
      StageReport r = run_stage(e, alg, u, budget, xtol, o, t);
      r.origin = starts[i].first;
      u = r.u;
      s.stages.push_back(r);
    }
    s.minima.push_back({starts[i].first, u, e.evaluate(u).objective});
  }

  if (e.has_best() && remaining() > 0) snap_to_bounds(e, t.progress);
  s.evaluations = e.evaluations() - start_evals;
  if (e.has_best()) {
    s.u_best = e.best_u();
    s.objective = e.best_objective();
  }
  // Converged: the chain that ends closest to the best point met its tolerance at its last stage.
  const StageReport* best_stage = nullptr;
  for (const auto& st : s.stages)
    if (st.role == "local" && (!best_stage || st.objective <= best_stage->objective)) best_stage = &st;
  if (!best_stage && !s.stages.empty()) best_stage = &s.stages.back();
  if (best_stage) {
    s.status = best_stage->status;
    s.converged = e.has_best() && met_tolerance(best_stage->status) && best_stage->role == "local";
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace luding::fit
