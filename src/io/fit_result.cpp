#include "dem.hpp"
#include "fit_result.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "echo.hpp"
#include "friction_problem.hpp"
#include "fit/damping.hpp"
#include "fit/manual.hpp"
#include "fit/mechanism.hpp"
#include "fit/tangential.hpp"
#include "fit/text.hpp"
#include "results.hpp"
#include "warning_merge.hpp"

namespace luding::io {

using nlohmann::json;

namespace {

std::string fmt(double x) { return fit::num(x, 4); }

// `parameters` in symbols (absolute kp, kc) and `manual` in the manual's names, with the
// propagated standard deviations (fit/manual.hpp): every fittable row of the table.
// e: eq. (10) inverted at the fitted k1 (fit/damping.hpp); null without the masses.
json restitution_of(const model::LawParams& p, double m_eff) {
  return std::isfinite(m_eff) ? number_or_null(fit::restitution_from_gamma(p.gamma_n, m_eff, p.k1)) : json(nullptr);
}

// The tangential rows (μ, k_t/k1, γ_t/γ_n) only in a friction calibration (oblique data): a
// head-on fit's result is as it was. In `manual` (the DEM code's names: coefficientFriction, and
// tan_luding's coeffFrictionStiffness, FrictionViscosity) the ratios only when fitted, so that the
// case `export` rebuilds keeps its conventions.tangential_stiffness / tangential_damping.
json parameters_json(const model::LawParams& p, double m_eff, bool oblique) {
  json j = json::object();
  for (fit::Param q : fit::fittable())
    if (oblique || !fit::is_tangential(q))
      j[fit::param_symbol(q)] = q == fit::Param::e ? restitution_of(p, m_eff) : json(fit::get(p, q));
  return j;
}

json manual_json(const std::vector<fit::ManualValue>& m, const fit::FitResult& r, double m_eff, bool oblique) {
  json j = json::object();
  auto fitted = [&](fit::Param q) { return std::find(r.params.begin(), r.params.end(), q) != r.params.end(); };
  // One damping form in the manual's names: coefficientRestitution (γ_n has no manual-page name).
  for (const auto& v : m) {
    if (v.param == fit::Param::gamma_n) continue;
    if (fit::is_tangential(v.param) && !(oblique && (v.param == fit::Param::mu || fitted(v.param)))) continue;
    j[v.param.spec().name] = v.param == fit::Param::e ? restitution_of(r.law, m_eff) : json(v.value);
  }
  return j;
}

// docs/fit.md "Intervals": 1σ and 2σ, linearised or profile likelihood, and why.
json intervals_json(const fit::FitResult& r) {
  json out = json::object();
  for (std::size_t i = 0; i < r.params.size() && i < r.profiles.intervals.size(); ++i) {
    const fit::Interval& v = r.profiles.intervals[i];
    out[fit::param_symbol(r.params[i])] = {{"interval_kind", fit::interval_kind_name(v.kind)},
                                           {"reason", v.reason},
                                           {"lower", number_or_null(v.lo)},
                                           {"upper", number_or_null(v.hi)},
                                           {"lower_2sigma", number_or_null(v.lo_2sigma)},
                                           {"upper_2sigma", number_or_null(v.hi_2sigma)},
                                           {"lower_at_bound", v.lo_at_bound},
                                           {"upper_at_bound", v.hi_at_bound}};
  }
  return out;
}

// The bounds as fitted (derived ones filled in: docs/fit.md "Bounds").
json bounds_json(const fit::FitResult& r) {
  json b = json::object();
  for (std::size_t i = 0; i < r.params.size() && i < r.bounds.size(); ++i)
    b[fit::param_symbol(r.params[i])] = {r.bounds[i].first, r.bounds[i].second};
  return b;
}

json manual_std_json(const fit::FitResult& r) {
  json j = json::object();
  for (const auto& v : fit::manual_form(r)) {
    const bool fitted = std::find(r.params.begin(), r.params.end(), v.param) != r.params.end();
    if (v.param != fit::Param::gamma_n && (fitted || !fit::is_tangential(v.param)))  // as `manual`
      j[v.param.spec().name] = number_or_null(v.std);
  }
  return j;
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
    degeneracies.push_back({{"direction_exponents", dir},
                            {"relative_singular_value", d.singular_value},
                            {"determined", fit::determined_combinations(d, r.params, r.values)}});
  }
  return {{"std", std_j},
          {"relative_std", rel},
          {"order", order},
          {"correlation", matrix_json(u.correlation)},
          {"covariance", matrix_json(u.covariance)},
          {"manual_std", manual_std_json(r)},
          {"chi2", u.chi2},
          {"dof", u.dof},
          {"reduced_chi2", number_or_null(u.reduced_chi2)},
          {"scaled_by_reduced_chi2", u.scaled},
          {"relative_singular_values", u.singular_values},
          {"degeneracies", degeneracies},
          {"jacobian_evaluations", u.evaluations},
          {"jacobian_step", u.step},
          {"note",
           "linearised at the optimum: finite-difference Jacobian in the fitted coordinates, "
           "covariance (J^T W J)^-1 scaled by the reduced chi^2 when dof > 0; null = not identifiable"}};
}

json residuals_json(const fit::FitResult& r) {
  json a = json::array();
  for (const auto& res : r.residuals) {
    json e{{"target", fit::quantity_name(res.datum.target)},     {"index", res.datum.index},
           {"measured", res.datum.measured}, {"model", number_or_null(res.model)},
           {"sigma", res.datum.sigma},       {"normalized", number_or_null(res.weighted)}};
    e[fit::abscissa_name(res.datum.abscissa_kind)] = res.datum.abscissa;
    if (!res.method.empty()) e["method"] = res.method;
    a.push_back(e);
  }
  return a;
}

json optimizer_json(const fit::FitResult& r, long max_evaluations, unsigned seed) {
  const auto& s = r.optimizer;
  json stages = json::array(), minima = json::array();
  for (const auto& st : s.stages)
    stages.push_back({{"role", st.role},
                      {"algorithm", st.algorithm},
                      {"origin", st.origin},
                      {"evaluations", st.evaluations},
                      {"status", st.status},
                      {"objective", st.objective}});
  for (const auto& m : s.minima) minima.push_back({{"origin", m.origin}, {"objective", m.objective}});
  json basins = json::array();  // a multi-fidelity (dt-aware) fit: every basin polished, docs/fit.md
  for (const auto& b : s.basins) {
    json at = json::object();
    for (std::size_t i = 0; i < b.values.size() && i < r.params.size(); ++i) at[fit::param_symbol(r.params[i])] = b.values[i];
    basins.push_back({{"origin", b.origin},
                      {"parameters", at},
                      {"continuum_objective", std::isfinite(b.continuum_objective) ? json(b.continuum_objective) : json()},
                      {"objective", std::isfinite(b.objective) ? json(b.objective) : json()}});
  }
  return {{"algorithm", s.algorithm},
          {"not_converged", s.not_converged.empty() ? json() : json(s.not_converged)},
          {"global_rounds", s.global_rounds},
          {"basins", basins},
          {"status", s.status},
          {"converged", s.converged},
          {"agreed", s.agreed},
          {"evaluations", s.evaluations},
          {"max_evaluations", max_evaluations},
          {"seed", seed},
          {"seconds", s.seconds},
          {"stages", stages},
          {"local_minima", minima}};
}

json derived_fit_json(const Target& t, const fit::FitResult& r) {
  json d = derived_json(r.law, t.c.pair);
  const double m = t.c.pair.m_eff;
  d["v_star"] = std::isfinite(m) ? number_or_null(model::delta_star(r.law) * std::sqrt(r.law.k1 / m)) : json(nullptr);
  d["contact_time_kp"] = number_or_null(r.contact_time_kp);
  d["dem_time_step"] = number_or_null(r.dem_time_step);
  d["dem_time_step_note"] = "dt = t_c/50 with t_c = pi sqrt(m*/kp), the stiffest line (model.md section 6)";
  return d;
}

json truth_json(const Target& t, const fit::FitResult& r) {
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

}  // namespace

Case fitted_case(const Target& t, const fit::FitResult& r) {
  Case c = t.c;
  c.law = r.law;
  if (!t.oblique.empty()) apply_tangential(c, t.c.law);  // μ and the ratios in the echo too
  return c;
}

namespace {
// The unit of a symbol's value: kp and kc are absolute (N/m) though their manual names are ratios.
std::string symbol_unit(fit::Param q) {
  const auto& row = q.spec();
  if (row.given == model::Given::ratio_to_k1) return "N/m";
  return std::string(row.unit) == "-" ? "" : row.unit;
}

// "[2.906e+05, 3.297e+05] (profile, lower at bound)": the 1σ interval `intervals` reports.
std::string interval_text(const fit::Interval& v) {
  if (v.kind == fit::IntervalKind::undetermined || !std::isfinite(v.lo) || !std::isfinite(v.hi)) return "undetermined";
  std::string s = "[" + fmt(v.lo) + ", " + fmt(v.hi) + "] (" + fit::interval_kind_name(v.kind);
  if (v.lo_at_bound || v.hi_at_bound)
    s += v.lo_at_bound && v.hi_at_bound ? ", both ends at bounds"
         : v.lo_at_bound                ? ", lower at bound"
                                        : ", upper at bound";
  return s + ")";
}
}  // namespace

std::string fit_table(const fit::FitResult& r) {
  std::ostringstream s;
  s << "fit: " << std::left << std::setw(11) << "parameter" << std::setw(19) << "value" << std::setw(50)
    << "1 sigma interval (kind, as in intervals)"
    << "manual name = value\n";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const fit::Param q = r.params[i];
    const std::string unit = symbol_unit(q);
    const bool ratio = q.spec().given == model::Given::ratio_to_k1;
    const std::string iv = i < r.profiles.intervals.size() ? interval_text(r.profiles.intervals[i]) : "n/a";
    // The manual's value: kp/k1 and kc/k1 as ratios, the others as fitted.
    const std::string manual = std::string(q.spec().name) + " = " +
                               (ratio ? fmt(r.values[i] / r.law.k1) + " (" + fit::param_symbol(q) + "/k1)"
                                      : fmt(r.values[i]) + (unit.empty() ? "" : " " + unit));
    s << "fit: " << std::left << std::setw(11) << fit::param_symbol(q) << std::setw(19)
      << (fmt(r.values[i]) + (unit.empty() ? "" : " " + unit)) << std::setw(50) << (iv + " ") << manual << "\n";
  }
  return s.str();
}

// Every warning of the fit, one line per kind (io/warning_merge.hpp): the input checks first,
// then the fit's, then the mechanism of the slowest impact (fit/mechanism.hpp).
std::vector<std::string> all_warnings(const Target& t, const fit::FitResult& r) {
  std::vector<std::string> w = t.input_warnings;
  w.insert(w.end(), r.warnings.begin(), r.warnings.end());
  if (const std::string f = tangential_export_warning(t, r.law); !f.empty()) w.push_back(f);
  if (!t.restitution.empty() && !t.c.dem.on && std::isfinite(t.c.pair.m_eff)) {
    const auto slowest = std::min_element(t.restitution.begin(), t.restitution.end(),
                                          [](const auto& a, const auto& b) { return a.velocity < b.velocity; });
    try {
      const std::string m = fit::mechanism_warning(fit::loss_split(r.law, t.c.pair, continuum(t.c.solver), slowest->velocity));
      if (!m.empty()) w.push_back(m);
    } catch (const std::exception&) {
      // a diagnostic only: a collision the engine cannot solve has no mechanism to report
    }
  }
  return merge_warnings(w);
}

json fit_json(const Target& t, const fit::FitResult& r, long max_evaluations, unsigned seed) {
  json j = result_header("fit", fitted_case(t, r));
  json free = json::array();
  for (auto q : r.params) free.push_back(fit::param_symbol(q));
  const double m = t.c.pair.m_eff;
  const bool oblique = !t.oblique.empty();
  j.update(json{{"parameters", parameters_json(r.law, m, oblique)},
                {"manual", manual_json(fit::manual_form(r), r, m, oblique)},
                {"free", free},
                {"bounds", bounds_json(r)},
                {"k1_hertz", number_or_null(r.k1_hertz)},
                {"converged", r.converged},
                {"objective", r.objective},
                {"evaluations", r.evaluations},
                {"residuals", residuals_json(r)},
                {"uncertainty", uncertainty_json(r)},
                {"intervals", intervals_json(r)},
                {"profile_evaluations", r.profiles.evaluations},
                {"warnings", all_warnings(t, r)},
                {"derived", derived_fit_json(t, r)},
                {"optimizer", optimizer_json(r, max_evaluations, seed)},
                {"methods", r.methods},
                {"method", r.methods.empty() ? json(nullptr) : json(r.methods.front())}});
  if (!t.truth.is_null()) j["truth"] = truth_json(t, r);
  if (!t.synthetic.is_null()) j["synthetic"] = t.synthetic;
  return j;
}

}  // namespace luding::io
