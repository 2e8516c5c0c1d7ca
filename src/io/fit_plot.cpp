#include "fit_plot.hpp"

#include <algorithm>
#include <cmath>

#include "engine/collide.hpp"
#include "engine/pull_off.hpp"
#include "plot.hpp"

namespace luding::io {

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
Series collision_curve(const Target& t, const fit::FitResult& r, double lo, double hi, bool time) {
  Series s{"fitted model", kModelStyle, {}};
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
Plot velocity_panel(const Target& t, const fit::FitResult& r, const std::vector<D>& data, bool time) {
  Plot p{time ? "Contact time vs impact velocity" : "Restitution vs impact velocity (head-on)",
         "approach velocity v_0 [m/s]", time ? "contact time" : "restitution e", true, false, {}, {}, "", time ? "s" : ""};
  Series d{"data (1 sigma)", kDataStyle, {}};
  double lo = INFINITY, hi = 0;
  for (const auto& x : data) {
    d.rows.push_back({x.velocity, x.value, x.sigma});
    lo = std::min(lo, x.velocity);
    hi = std::max(hi, x.velocity);
  }
  p.series = {collision_curve(t, r, lo / 1.5, hi * 1.5, time), d};
  return p;
}

Plot pull_off_panel(const Target& t, const fit::FitResult& r) {
  const bool by_force = std::all_of(t.pull_off.begin(), t.pull_off.end(), [](const auto& d) { return !std::isnan(d.preload_force); });
  Plot p{"Pull-off force vs preload", by_force ? "preload force" : "preload overlap",
         "pull-off force (most negative F_n)", false, false, {}, {}, by_force ? "N" : "m", "N"};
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

}  // namespace

void plot_fit(const Target& t, const fit::FitResult& r, const std::string& file) {
  std::vector<Plot> panels;
  if (!t.restitution.empty()) panels.push_back(velocity_panel(t, r, t.restitution, false));
  if (!t.pull_off.empty()) panels.push_back(pull_off_panel(t, r));
  if (!t.contact_time.empty()) panels.push_back(velocity_panel(t, r, t.contact_time, true));
  render(panels, file, t.description);
}

}  // namespace luding::io
