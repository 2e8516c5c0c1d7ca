#include "nlopt_stage.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>

namespace luding::fit {

// optimizer.hpp's budget and pipeline defaults, next to the stage table they refer to.
std::string auto_algorithm() { return "crs2+neldermead+bobyqa"; }

long default_budget(std::size_t n, std::size_t collision_data, std::size_t other_data) {
  const double per_eval = 3e-6 * double(collision_data) + 1e-6 * double(other_data);  // [s]
  const long by_size = std::max<long>(4000, 250 * static_cast<long>(n * n));
  if (!(per_eval > 0.0)) return by_size;
  // 1 s nominal, but at least 1000 evaluations unless those cost more than 10 s nominal: bounded
  // in time for any data size (1e5 restitution data: 33 evaluations, not 1000 = 300 s).
  const auto within = [&](double seconds) { return static_cast<long>(seconds / per_eval); };
  return std::max<long>(10, std::max(std::min<long>(1000, within(10.0)), std::min(by_size, within(1.0))));
}

}  // namespace luding::fit

namespace luding::fit::detail {

namespace {

constexpr Stage stages[] = {{"direct_l", "GN_DIRECT_L", nlopt::GN_DIRECT_L, true},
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
    static_cast<nlopt::opt*>(t->opt)->force_stop();
    return HUGE_VAL;
  }
}

}  // namespace

const Stage& stage_named(const char* name) {
  for (const Stage& s : stages)
    if (std::string(s.name) == name) return s;
  throw std::invalid_argument(std::string("optimizer.algorithm: unknown stage '") + name + "'");
}

Pipeline parse_pipeline(const std::string& spec) {
  Pipeline p;
  std::stringstream in(spec == "auto" ? auto_algorithm() : spec);
  std::string known;
  for (const Stage& s : stages) known += std::string(known.empty() ? "" : ", ") + s.name;
  for (std::string token; std::getline(in, token, '+');) {
    const auto* it =
        std::find_if(std::begin(stages), std::end(stages), [&](const Stage& s) { return token == s.name; });
    if (it == std::end(stages))
      throw std::invalid_argument("optimizer.algorithm: unknown stage '" + token + "' (known: auto, " + known + ")");
    if (it->global && (!p.local.empty() || !p.global.empty()))
      throw std::invalid_argument("optimizer.algorithm: a global stage must come first, once: '" + spec + "'");
    (it->global ? p.global : p.local).push_back(*it);
  }
  if (p.global.empty() && p.local.empty()) throw std::invalid_argument("optimizer.algorithm: empty");
  return p;
}

StageReport run_stage(Evaluator& e, const Stage& stage, std::vector<double> u, long budget, double xtol,
                      const OptimizerOptions& o, Trampoline& t) {
  const auto n = static_cast<unsigned>(e.size());
  nlopt::opt opt(static_cast<nlopt::algorithm>(stage.algorithm), n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(static_cast<int>(std::max<long>(budget, 1)));
  if (t.seconds_left > 0.0) opt.set_maxtime(t.seconds_left);
  if (stage.algorithm == nlopt::G_MLSL_LDS) {
    nlopt::opt sub(nlopt::LN_BOBYQA, n);  // MLSL's own local searches
    sub.set_xtol_abs(1e-6);
    opt.set_local_optimizer(sub);
  }
  if (!stage.global) {
    opt.set_xtol_abs(xtol);
    opt.set_initial_step(0.02);
  } else {
    nlopt::srand(o.seed);
    const bool population =
        stage.algorithm == nlopt::GN_CRS2_LM || stage.algorithm == nlopt::GN_ISRES || stage.algorithm == nlopt::GN_ESCH;
    if (population && o.population_per_dim > 0)
      opt.set_population(static_cast<unsigned>(o.population_per_dim) * (n + 1));
  }
  t.opt = &opt;
  opt.set_min_objective(trampoline, &t);
  const long before = e.evaluations();
  nlopt::result res = nlopt::FAILURE;
  double f = HUGE_VAL;
  try {
    res = opt.optimize(u, f);
  } catch (const nlopt::roundoff_limited&) {
    res = nlopt::ROUNDOFF_LIMITED;  // x holds a good point
  } catch (const nlopt::forced_stop&) {
    res = nlopt::FORCED_STOP;
  } catch (const std::runtime_error&) {
    res = nlopt::FAILURE;
  }
  t.opt = nullptr;
  if (t.error) std::rethrow_exception(t.error);
  for (double& x : u) x = std::clamp(x, 0.0, 1.0);  // BOBYQA may step out by round-off
  StageReport r;
  r.role = stage.global ? "global" : "local";
  r.algorithm = stage.nlopt_name;
  r.evaluations = e.evaluations() - before;
  r.status = status_name(res);
  r.u = u;
  r.objective = e.evaluate(u).objective;
  return r;
}

// Good global points far apart (∞-norm > 0.1 in the unit cube) from each other and from `taken`.
std::vector<std::vector<double>> distinct_candidates(std::vector<std::pair<double, std::vector<double>>> pts,
                                                     std::vector<std::vector<double>> taken, std::size_t want) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<double>> out;
  for (const auto& pt : pts) {  // no structured binding: clang 14 cannot capture one in a lambda
    const double f = pt.first;
    const std::vector<double>& u = pt.second;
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

// Halton point `index` (bases 2, 3, 5, ...): deterministic, low-discrepancy restart points.
std::vector<double> halton(std::size_t dim, unsigned long index) {
  static constexpr unsigned bases[] = {2, 3, 5, 7, 11, 13, 17, 19};
  std::vector<double> u(dim);
  for (std::size_t d = 0; d < dim; ++d) {
    double f = 1.0, r = 0.0;
    for (unsigned long i = index; i > 0; i /= bases[d % 8]) {
      f /= bases[d % 8];
      r += f * static_cast<double>(i % bases[d % 8]);
    }
    u[d] = r;
  }
  return u;
}

}  // namespace luding::fit::detail
