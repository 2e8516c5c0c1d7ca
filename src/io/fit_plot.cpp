#include "dem.hpp"
#include "fit_plot.hpp"
#include "engine/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/collide.hpp"
#include "engine/pull_off.hpp"
#include "io/dem_fit.hpp"
#include "io/fit_plot_oblique.hpp"
#include "plot.hpp"

namespace luding::io {

namespace {

constexpr const char* kDataStyle = "yerrorbars pt 7 ps 0.8 lc rgb '#d62728'";
constexpr const char* kModelStyle = "lines lw 2 lc rgb '#1f77b4'";
// Every panel keeps this right margin (characters): the panels align and the last one has room
// for the parameter box beside its key.
constexpr const char* kMargin = "set rmargin 36";

std::vector<double> spaced(double a, double b, int n, bool log) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const double s = i / double(n - 1);
    v.push_back(log ? a * std::pow(b / a, s) : a + (b - a) * s);
  }
  return v;
}

// A fitted-model curve over the velocities: restitution or contact time (gaps where undefined).
Series collision_curve(const Target& t, const fit::FitResult& r, double lo, double hi, bool time) {
  Series s{"fitted model", kModelStyle, {}};
  model::Scene scene;
  scene.pair = t.c.pair;
  for (double v : spaced(lo, hi, 240, true)) {
    scene.approach_speed = v;
    try {
      const model::CollisionResult c = engine::collide(r.law, scene, continuum(t.c.solver));
      const double y = time ? c.contact_time : c.restitution;
      s.rows.push_back(std::isfinite(y) ? std::vector<double>{v, y} : std::vector<double>{});
    } catch (const std::exception&) {
      s.rows.push_back({});  // a point the engine cannot solve: leave a gap
    }
  }
  return s;
}

// The dt-aware model (case.dem): the code's replay at the fitted parameters, phase mean with its
// min–max band over the start phases (docs/fit.md "dt-aware fit") — what the fit matched.
std::vector<Series> replay_curves(const Target& t, const fit::FitResult& r, double lo, double hi) {
  const fit::DemForward f = dem_forward(t.c);
  const std::string code = dem::code_name(t.c.dem.code);
  Series band{code + " replay: min-max over " + std::to_string(f.phases) + " phases",
              "filledcurves fs transparent solid 0.25 noborder lc rgb '#1f77b4'",
              {}};
  Series mean{"fitted model: " + code + " replay at its dt (phase mean)", kModelStyle, {}};
  for (double v : spaced(lo, hi, 120, true)) {
    try {
      const dem::PhaseSummary ps = engine::replay_phases(fit::dem_setup(f, r.law, v), f.phases);
      band.rows.push_back({v, ps.min, ps.max});
      mean.rows.push_back({v, ps.mean});
    } catch (const std::exception&) {
      band.rows.push_back({});  // a replay that hits a limit: leave a gap
      mean.rows.push_back({});
    }
  }
  return {band, mean};
}

template <class D>
Plot velocity_panel(const Target& t, const fit::FitResult& r, const std::vector<D>& data, bool time) {
  Plot p{time ? "Contact time vs impact velocity" : "Restitution vs impact velocity (head-on)",
         "approach velocity v_0 [m/s]",
         time ? "contact time" : "restitution e",
         true,
         false,
         {},
         {},
         "",
         time ? "s" : ""};
  Series d{"data (1 sigma)", kDataStyle, {}};
  double lo = INFINITY, hi = 0;
  for (const auto& x : data) {
    d.rows.push_back({x.velocity, x.value, x.sigma});
    lo = std::min(lo, x.velocity);
    hi = std::max(hi, x.velocity);
  }
  Series continuum = collision_curve(t, r, lo / 1.5, hi * 1.5, time);
  if (time || !t.c.dem.on) {
    p.series = {continuum, d};
    return p;
  }
  // dt-aware: the replay is the fitted model; the continuum law with the same parameters is
  // dashed, for comparison (their difference is the dt bias of the result's "dem" block).
  continuum.title = "continuum law, same parameters (comparison)";
  continuum.style = "lines lw 1.5 dt 2 lc rgb '#555555'";
  p.series = replay_curves(t, r, lo / 1.5, hi * 1.5);
  p.series.push_back(continuum);
  p.series.push_back(d);
  return p;
}

Plot pull_off_panel(const Target& t, const fit::FitResult& r) {
  const bool by_force =
      std::all_of(t.pull_off.begin(), t.pull_off.end(), [](const auto& d) { return !std::isnan(d.preload_force); });
  Plot p{"Pull-off force vs preload",
         by_force ? "preload force" : "preload overlap",
         "pull-off force (most negative F_n)",
         false,
         false,
         {},
         {},
         by_force ? "N" : "m",
         "N"};
  Series d{"data (1 sigma)", kDataStyle, {}};
  double hi = 0;
  for (const auto& x : t.pull_off) {
    engine::Preload load;
    load.force = x.preload_force;
    load.overlap = x.preload_overlap;
    const double at = by_force ? x.preload_force : engine::preload_overlap(r.law, load);
    d.rows.push_back({at, x.value, x.sigma});
    hi = std::max(hi, at);
  }
  Series m{"fitted model", kModelStyle, {}};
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

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// "k1 = 4542 ± 60 N/m (linearised)" or "kp = 4.1e+04 +3e+03/−2e+03 N/m (profile)": the 1σ interval
// of `intervals`, labelled with its kind.
std::string parameter_line(fit::Param p, double x, const fit::Interval& iv) {
  const auto& row = p.spec();
  const std::string si = row.given == model::Given::ratio_to_k1 ? "N/m" : std::string(row.unit) == "-" ? "" : row.unit;
  const Prefix pre = si.empty() ? Prefix{"", 1.0} : si_prefix(std::fabs(x));  // µm, mN as on the axes
  const std::string unit = si.empty() ? "" : std::string(" ") + pre.symbol + si;
  const double f = pre.factor;
  std::string s = std::string(p == fit::Param::phi_f ? "φf" : fit::param_symbol(p)) + " = " + format("%.4g", x / f);
  if (iv.kind == fit::IntervalKind::undetermined || !std::isfinite(iv.lo) || !std::isfinite(iv.hi)) return s + unit + " (undetermined)";
  if (iv.kind == fit::IntervalKind::linearised) return s + " ± " + format("%.2g", 0.5 * (iv.hi - iv.lo) / f) + unit + " (linearised)";
  return s + format(" +%.2g/−%.2g", (iv.hi - x) / f, (x - iv.lo) / f) + unit + " (profile)";
}

// The fitted values with their 1σ intervals and χ²/dof, as labels right of the residual panel.
std::vector<std::string> parameter_box(const fit::FitResult& r) {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < r.params.size(); ++i)
    lines.push_back(parameter_line(r.params[i], r.values[i], r.profiles.intervals.at(i)));
  const int dof = r.uncertainty.dof;
  lines.push_back(dof > 0 ? format("χ²/dof = %.4g/%.0f = %.3g", r.objective, dof, r.objective / dof)
                          : format("χ² = %.4g (dof %.0f)", r.objective, dof));
  std::vector<std::string> out;
  for (std::size_t k = 0; k < lines.size(); ++k)
    out.push_back("set label " + std::to_string(k + 1) + " '" + lines[k] + "' at graph 1.03, graph " +
                  format("%.3f", 0.66 - 0.075 * double(k)) + " left noenhanced font ',10'");
  return out;
}

// (model − data)/σ of every datum, one series per target, with the ±1 and ±2 lines; undefined
// model values (a contact time of a pair that sticks) are left out.
Plot residual_panel(const fit::FitResult& r) {
  Plot p{"Normalised residuals", "datum (in target order)", "(model − data)/σ", false, false, {}, {}, "", ""};
  static constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::map<fit::Quantity, std::size_t> series;
  double largest = 2.5;
  for (std::size_t i = 0; i < r.residuals.size(); ++i) {
    const auto& res = r.residuals[i];
    if (!std::isfinite(res.model)) continue;
    auto [it, fresh] = series.emplace(res.datum.target, p.series.size());
    if (fresh)
      p.series.push_back({fit::quantity_name(res.datum.target),
                          std::string("impulses lw 6 lc rgb '") + kColours[it->second % 5] + "'",
                          {}});
    p.series[it->second].rows.push_back({double(i + 1), res.weighted});
    largest = std::max(largest, std::fabs(res.weighted));
  }
  const std::string y = format("%.3g", 1.1 * largest);
  p.extra = {kMargin, "set xrange [0:" + std::to_string(r.residuals.size() + 1) + "]",
             "set yrange [-" + y + ":" + y + "]", "set xtics 1",
             "set arrow from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444'"};
  for (int level : {-2, -1, 1, 2})
    p.extra.push_back("set arrow from graph 0, first " + std::to_string(level) + " to graph 1, first " +
                      std::to_string(level) + " nohead dt 2 lc rgb '" + (std::abs(level) == 2 ? "#d62728" : "#888888") +
                      "'");
  const auto box = parameter_box(r);
  p.extra.insert(p.extra.end(), box.begin(), box.end());
  return p;
}

}  // namespace

void plot_fit(const Target& t, const fit::FitResult& r, const std::string& file) {
  std::vector<Plot> panels;
  if (!t.restitution.empty()) panels.push_back(velocity_panel(t, r, t.restitution, false));
  if (!t.pull_off.empty()) panels.push_back(pull_off_panel(t, r));
  if (!t.contact_time.empty()) panels.push_back(velocity_panel(t, r, t.contact_time, true));
  for (Plot& p : oblique_fit_panels(t, r)) panels.push_back(std::move(p));  // friction: against θ
  for (auto& p : panels) p.extra.push_back(kMargin);
  if (!r.residuals.empty()) panels.push_back(residual_panel(r));
  render(panels, file, t.description);
}

}  // namespace luding::io
