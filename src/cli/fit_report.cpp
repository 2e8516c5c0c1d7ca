#include "fit_report.hpp"

#include <algorithm>
#include <cmath>

#include "engine/collide.hpp"
#include "fit/damping.hpp"
#include "engine/pull_off.hpp"
#include "io/plot.hpp"
#include "io/results.hpp"

namespace luding::cli {

using nlohmann::json;
using io::number_or_null;

namespace {

// e: eq. (10) inverted at the fitted k1 (fit/damping.hpp); null without the masses.
json restitution_of(const model::LawParams& p, double m_eff) {
  return std::isfinite(m_eff) ? number_or_null(fit::restitution_from_gamma(p.gamma_n, m_eff, p.k1)) : json(nullptr);
}

json parameters_json(const model::LawParams& p, double m_eff) {
  return {{"k1", p.k1}, {"kp", p.kp}, {"kc", p.kc}, {"phi_f", p.phi_f}, {"f0", p.f0},
          {"gamma_n", p.gamma_n}, {"e", restitution_of(p, m_eff)}};
}

// The manual's names (model.md §2): ratios to k1 for kp and kc.
json manual_json(const model::LawParams& p, double m_eff) {
  return {{"elasticStiffness", p.k1}, {"coefficientMaxElasticStiffness", p.kp / p.k1},
          {"coefficientAdhesionStiffness", p.kc / p.k1}, {"coefficientPlasticityDepth", p.phi_f},
          {"pullOffForce", p.f0}, {"coefficientRestitution", restitution_of(p, m_eff)}};
}

// Linear propagation of the covariance to the manual's ratios r = x/k1:
// var(r) = r² [var x/x² + var k1/k1² − 2 cov(x, k1)/(x k1)].
json manual_std_json(const fit::FitResult& r) {
  const auto& u = r.uncertainty;
  auto index = [&](fit::Param q) -> int {
    for (std::size_t i = 0; i < r.params.size(); ++i)
      if (r.params[i] == q) return int(i);
    return -1;
  };
  auto sd = [&](fit::Param q) { const int i = index(q); return i < 0 ? 0.0 : u.std[i]; };
  auto cov = [&](fit::Param a, fit::Param b) {
    const int i = index(a), j = index(b);
    return i < 0 || j < 0 ? 0.0 : u.covariance[i][j];
  };
  const model::LawParams& p = r.law;
  auto ratio_sd = [&](fit::Param q, double x) {
    if (index(q) < 0 && index(fit::Param::k1) < 0) return 0.0;
    const double rr = x / p.k1, sx = sd(q), sk = sd(fit::Param::k1);
    if (std::isnan(sx) || std::isnan(sk)) return std::nan("");
    const double v = rr * rr * (sx * sx / (x * x) + sk * sk / (p.k1 * p.k1) - 2 * cov(q, fit::Param::k1) / (x * p.k1));
    return std::sqrt(std::max(0.0, v));
  };
  return {{"elasticStiffness", number_or_null(sd(fit::Param::k1))},
          {"coefficientMaxElasticStiffness", number_or_null(ratio_sd(fit::Param::kp, p.kp))},
          {"coefficientAdhesionStiffness", p.kc > 0 ? number_or_null(ratio_sd(fit::Param::kc, p.kc)) : json(nullptr)},
          {"coefficientPlasticityDepth", number_or_null(sd(fit::Param::phi_f))},
          {"pullOffForce", number_or_null(sd(fit::Param::f0))},
          {"coefficientRestitution", index(fit::Param::e) < 0 ? json(nullptr) : number_or_null(sd(fit::Param::e))}};
}

json matrix_json(const std::vector<std::vector<double>>& m) {
  json a = json::array();
  for (const auto& row : m) {
    json r = json::array();
    for (double x : row) r.push_back(number_or_null(x));
    a.push_back(r);
  }
  return a;
}

json uncertainty_json(const fit::FitResult& r) {
  const auto& u = r.uncertainty;
  json std_j = json::object(), rel = json::object(), order = json::array();
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const std::string s = fit::param_symbol(r.params[i]);
    std_j[s] = number_or_null(u.std[i]);
    rel[s] = r.values[i] != 0.0 ? number_or_null(u.std[i] / std::fabs(r.values[i])) : json(nullptr);
    order.push_back(s);
  }
  json degeneracies = json::array();
  for (const auto& d : u.degeneracies) {
    json dir = json::object();
    for (std::size_t i = 0; i < r.params.size(); ++i) dir[fit::param_symbol(r.params[i])] = d.direction[i];
    degeneracies.push_back({{"direction_exponents", dir}, {"relative_singular_value", d.singular_value},
                            {"determined", fit::determined_combinations(d, r.params, r.values)}});
  }
  return {{"std", std_j}, {"relative_std", rel}, {"order", order}, {"correlation", matrix_json(u.correlation)},
          {"covariance", matrix_json(u.covariance)}, {"manual_std", manual_std_json(r)},
          {"chi2", u.chi2}, {"dof", u.dof}, {"reduced_chi2", number_or_null(u.reduced_chi2)},
          {"scaled_by_reduced_chi2", u.scaled}, {"relative_singular_values", u.singular_values},
          {"degeneracies", degeneracies}, {"jacobian_evaluations", u.evaluations}, {"jacobian_step", u.step},
          {"note", "linearised at the optimum: finite-difference Jacobian in the fitted coordinates, "
                   "covariance (J^T W J)^-1 scaled by the reduced chi^2 when dof > 0; null = not identifiable"}};
}

// docs/fit.md "Intervals": 1σ and 2σ, linearised or profile likelihood, and why.
json intervals_json(const fit::FitResult& r) {
  json out = json::object();
  for (std::size_t i = 0; i < r.params.size() && i < r.profiles.intervals.size(); ++i) {
    const fit::Interval& v = r.profiles.intervals[i];
    out[fit::param_symbol(r.params[i])] = {
        {"interval_kind", v.kind}, {"reason", v.reason}, {"lower", number_or_null(v.lo)}, {"upper", number_or_null(v.hi)},
        {"lower_2sigma", number_or_null(v.lo_2sigma)}, {"upper_2sigma", number_or_null(v.hi_2sigma)},
        {"lower_at_bound", v.lo_at_bound}, {"upper_at_bound", v.hi_at_bound}};
  }
  return out;
}

json residuals_json(const fit::FitResult& r) {
  json a = json::array();
  for (const auto& res : r.residuals) {
    json e{{"target", res.datum.target}, {"index", res.datum.index}, {"measured", res.datum.measured},
           {"model", number_or_null(res.model)}, {"sigma", res.datum.sigma},
           {"normalized", number_or_null(res.weighted)}};
    e[res.datum.abscissa_name] = res.datum.abscissa;
    if (!res.method.empty()) e["method"] = res.method;
    a.push_back(e);
  }
  return a;
}

json optimizer_json(const fit::FitResult& r, long max_evaluations, unsigned seed) {
  const auto& s = r.optimizer;
  json stages = json::array(), minima = json::array();
  for (const auto& st : s.stages)
    stages.push_back({{"role", st.role}, {"algorithm", st.algorithm}, {"origin", st.origin},
                      {"evaluations", st.evaluations}, {"status", st.status}, {"objective", st.objective}});
  for (const auto& m : s.minima) minima.push_back({{"origin", m.origin}, {"objective", m.objective}});
  return {{"algorithm", s.algorithm}, {"status", s.status}, {"converged", s.converged},
          {"evaluations", s.evaluations}, {"max_evaluations", max_evaluations}, {"seed", seed},
          {"seconds", s.seconds}, {"stages", stages}, {"local_minima", minima}};
}

json derived_fit_json(const io::Target& t, const fit::FitResult& r) {
  json d = io::derived_json(r.law, t.c.pair);
  const double m = t.c.pair.m_eff;
  d["v_star"] = std::isfinite(m) ? number_or_null(model::delta_star(r.law) * std::sqrt(r.law.k1 / m)) : json(nullptr);
  d["contact_time_kp"] = number_or_null(r.contact_time_kp);
  d["dem_time_step"] = number_or_null(r.dem_time_step);
  d["dem_time_step_note"] = "dt = t_c/50 with t_c = pi sqrt(m*/kp), the stiffest line (model.md section 6)";
  return d;
}

json truth_json(const io::Target& t, const fit::FitResult& r) {
  json err = json::object();
  double worst = 0.0;
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const std::string s = fit::param_symbol(r.params[i]);
    if (!t.truth.contains(s)) continue;
    const double truth = t.truth.at(s).get<double>();
    const double e = truth != 0.0 ? std::fabs(r.values[i] - truth) / std::fabs(truth) : std::fabs(r.values[i]);
    err[s] = e;
    worst = std::max(worst, e);
  }
  return {{"values", t.truth}, {"relative_error", err}, {"max_relative_error", worst}};
}

// The bounds as fitted (derived ones filled in: docs/fit.md "Bounds").
json bounds_json(const fit::FitResult& r) {
  json b = json::object();
  for (std::size_t i = 0; i < r.params.size(); ++i)
    b[fit::param_symbol(r.params[i])] = {r.bounds[i].first, r.bounds[i].second};
  return b;
}

}  // namespace

json fit_json(const io::Target& t, const fit::FitResult& r, long max_evaluations, unsigned seed) {
  json j{{"ludingcal", {{"version", LUDINGCAL_VERSION}, {"command", "fit"}}}, {"configuration", t.c.resolved}};
  if (!t.c.notes.empty()) j["notes"] = t.c.notes;
  json free = json::array();
  for (auto q : r.params) free.push_back(fit::param_symbol(q));
  const double m = t.c.pair.m_eff;
  j.update(json{{"parameters", parameters_json(r.law, m)}, {"manual", manual_json(r.law, m)}, {"free", free},
                {"bounds", bounds_json(r)}, {"k1_hertz", number_or_null(r.k1_hertz)},
                {"converged", r.converged}, {"objective", r.objective}, {"evaluations", r.evaluations},
                {"residuals", residuals_json(r)}, {"uncertainty", uncertainty_json(r)}, {"intervals", intervals_json(r)},
                {"profile_evaluations", r.profiles.evaluations}, {"warnings", r.warnings},
                {"derived", derived_fit_json(t, r)}, {"optimizer", optimizer_json(r, max_evaluations, seed)},
                {"methods", r.methods}, {"method", r.methods.empty() ? json(nullptr) : json(r.methods.front())}});
  if (!t.truth.is_null()) j["truth"] = truth_json(t, r);
  if (!t.synthetic.is_null()) j["synthetic"] = t.synthetic;
  return j;
}

namespace {

constexpr const char* kDataStyle = "yerrorbars pt 7 ps 0.8 lc rgb '#d62728'";
constexpr const char* kModelStyle = "lines lw 2 lc rgb '#1f77b4'";

std::vector<double> spaced(double a, double b, int n, bool log) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const double s = i / double(n - 1);
    v.push_back(log ? a * std::pow(b / a, s) : a + (b - a) * s);
  }
  return v;
}

// A fitted-model curve over the velocities: restitution or contact time (gaps where undefined).
io::Series collision_curve(const io::Target& t, const fit::FitResult& r, double lo, double hi, bool time) {
  io::Series s{"fitted model", kModelStyle, {}};
  model::Scene scene;
  scene.pair = t.c.pair;
  for (double v : spaced(lo, hi, 240, true)) {
    scene.approach_speed = v;
    try {
      const model::CollisionResult c = engine::collide(r.law, scene, t.c.solver);
      const double y = time ? c.contact_time : c.restitution;
      s.rows.push_back(std::isfinite(y) ? std::vector<double>{v, y} : std::vector<double>{});
    } catch (const std::exception&) {
      s.rows.push_back({});  // a point the engine cannot solve: leave a gap
    }
  }
  return s;
}

template <class D>
io::Plot velocity_panel(const io::Target& t, const fit::FitResult& r, const std::vector<D>& data, bool time) {
  io::Plot p{time ? "Contact time vs impact velocity" : "Restitution vs impact velocity (head-on)",
             "approach velocity v_0 [m/s]", time ? "contact time [s]" : "restitution e", true, false, {}, {}};
  io::Series d{"data (1 sigma)", kDataStyle, {}};
  double lo = INFINITY, hi = 0;
  for (const auto& x : data) {
    d.rows.push_back({x.velocity, x.value, x.sigma});
    lo = std::min(lo, x.velocity);
    hi = std::max(hi, x.velocity);
  }
  p.series = {collision_curve(t, r, lo / 1.5, hi * 1.5, time), d};
  if (time) p.extra.push_back("set format y '%.4g'");
  return p;
}

io::Plot pull_off_panel(const io::Target& t, const fit::FitResult& r) {
  const bool by_force = std::all_of(t.pull_off.begin(), t.pull_off.end(), [](const auto& d) { return !std::isnan(d.preload_force); });
  io::Plot p{"Pull-off force vs preload", by_force ? "preload force [N]" : "preload overlap [m]",
             "pull-off force (most negative F_n) [N]", false, false, {}, {}};
  io::Series d{"data (1 sigma)", kDataStyle, {}};
  double hi = 0;
  for (const auto& x : t.pull_off) {
    engine::Preload load;
    load.force = x.preload_force;
    load.overlap = x.preload_overlap;
    const double at = by_force ? x.preload_force : engine::preload_overlap(r.law, load);
    d.rows.push_back({at, x.value, x.sigma});
    hi = std::max(hi, at);
  }
  io::Series m{"fitted model", kModelStyle, {}};
  for (double x : spaced(hi * 1e-3, hi * 1.3, 200, false)) {
    engine::Preload load;
    (by_force ? load.force : load.overlap) = x;
    try {
      m.rows.push_back({x, engine::pull_off(r.law, load)});
    } catch (const std::exception&) {
      m.rows.push_back({});
    }
  }
  p.series = {m, d};
  return p;
}

}  // namespace

void plot_fit(const io::Target& t, const fit::FitResult& r, const std::string& file) {
  std::vector<io::Plot> panels;
  if (!t.restitution.empty()) panels.push_back(velocity_panel(t, r, t.restitution, false));
  if (!t.pull_off.empty()) panels.push_back(pull_off_panel(t, r));
  if (!t.contact_time.empty()) panels.push_back(velocity_panel(t, r, t.contact_time, true));
  io::render(panels, file);
}

}  // namespace luding::cli
