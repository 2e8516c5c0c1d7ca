// The oblique panels of the `fit` plot (a friction fit, docs/fit.md "Friction calibration"): the
// data and the fitted model against the impact angle, in the Maw–Barber–Fawcett presentation of
// the angle sweep plot (io/angle_plot.cpp): e_t (with e_n data when given) in one panel, the
// rebound angle of the centres in the other. The model is fit::ObliqueTarget, what the fit
// matched (the case's engine: a replay at its dt with case.dem), along one curve per impact
// speed |v| = v_n / cos θ of the data.
#include "fit_plot_oblique.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fit/friction.hpp"

namespace luding::io {

namespace {
constexpr const char* kAngleAxis = "impact angle from the normal [deg]";
constexpr const char* kColours[] = {"#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

double impact_speed(const ObliqueDatum& d) { return d.normal_speed / std::cos(d.angle_deg * M_PI / 180.0); }

// The distinct impact speeds of the data (equal to 1e-9 relative: data given at one |v|).
std::vector<double> speeds(const std::vector<ObliqueDatum>& data) {
  std::vector<double> v;
  for (const ObliqueDatum& d : data) {
    const double s = impact_speed(d);
    if (std::none_of(v.begin(), v.end(), [&](double x) { return std::fabs(x - s) <= 1e-9 * x; })) v.push_back(s);
  }
  std::sort(v.begin(), v.end());
  return v;
}

std::string speed_text(double v) {
  char b[48];
  std::snprintf(b, sizeof b, "|v| = %.4g m/s", v);
  return b;
}

// The fitted model's quantity q over the data's angle range at impact speed v (gaps where the
// pair sticks or the engine cannot solve).
Series model_curve(const Target& t, const fit::FitResult& r, fit::Oblique q, double v, double lo, double hi,
                   const std::string& title, const std::string& colour, bool dashed) {
  Series s{title, std::string("lines lw ") + (dashed ? "1.5 dt 2" : "2") + " lc rgb '" + colour + "'", {}};
  model::Scene scene = t.c.scene;
  scene.pair = t.c.pair;
  constexpr int kPoints = 60;
  for (int i = 0; i < kPoints; ++i) {
    const double a = lo + (hi - lo) * i / double(kPoints - 1);
    try {
      const fit::ObliqueTarget m(q, 0, v * std::cos(a * M_PI / 180.0), a, 0.0, 1.0, scene, t.c.solver);
      const double y = m.model(r.law);
      s.rows.push_back(std::isfinite(y) ? std::vector<double>{a, y} : std::vector<double>{});
    } catch (const std::exception&) {
      s.rows.push_back({});
    }
  }
  return s;
}

Series data_series(const std::vector<ObliqueDatum>& data, const std::string& quantity, const std::string& title,
                   const char* point) {
  Series d{title, std::string("yerrorbars pt ") + point + " ps 0.8 lc rgb '#d62728'", {}};
  for (const ObliqueDatum& x : data)
    if (x.quantity == quantity) d.rows.push_back({x.angle_deg, x.value, x.sigma});
  return d;
}

bool has(const std::vector<ObliqueDatum>& data, const char* q) {
  return std::any_of(data.begin(), data.end(), [&](const ObliqueDatum& d) { return d.quantity == q; });
}
}  // namespace

std::vector<Plot> oblique_fit_panels(const Target& t, const fit::FitResult& r) {
  if (t.oblique.empty()) return {};
  double lo = 90.0, hi = 0.0;
  for (const ObliqueDatum& d : t.oblique) {
    lo = std::min(lo, d.angle_deg);
    hi = std::max(hi, d.angle_deg);
  }
  lo = std::max(0.5, lo - 5.0);  // a margin, inside (0, 90): θ = 90 has no normal speed
  hi = std::min(89.0, hi + 5.0);
  const std::vector<double> vs = speeds(t.oblique);
  Plot et{"Restitution vs impact angle (fitted friction)", kAngleAxis, "restitution", false, false, {}, {}, "", ""};
  Plot rb{"Rebound angle of the centres vs impact angle", kAngleAxis, "rebound angle [deg]", false, false, {}, {}, "",
          ""};
  const bool en = has(t.oblique, "restitution"), ra = has(t.oblique, "rebound_angle");
  for (std::size_t k = 0; k < vs.size(); ++k) {
    const std::string colour = kColours[k % 5], at = vs.size() > 1 ? ", " + speed_text(vs[k]) : "";
    et.series.push_back(model_curve(t, r, fit::Oblique::restitution_tangential, vs[k], lo, hi,
                                    "fitted model e_t" + at, colour, false));
    if (en)
      et.series.push_back(
          model_curve(t, r, fit::Oblique::restitution, vs[k], lo, hi, "fitted model e_n" + at, colour, true));
    rb.series.push_back(
        model_curve(t, r, fit::Oblique::rebound_angle, vs[k], lo, hi, "fitted model" + at, colour, false));
  }
  if (has(t.oblique, "restitution_tangential"))
    et.series.push_back(data_series(t.oblique, "restitution_tangential", "e_t data (1 sigma)", "7"));
  if (en) et.series.push_back(data_series(t.oblique, "restitution", "e_n data (1 sigma)", "5"));
  et.extra.push_back("set xzeroaxis lt -1");
  std::vector<Plot> out{et};
  if (ra) {
    rb.series.push_back(data_series(t.oblique, "rebound_angle", "data (1 sigma)", "7"));
    Series in{"impact angle (mirror rebound)", "lines dt 2 lw 1 lc rgb 'gray40'", {{lo, lo}, {hi, hi}}};
    rb.series.push_back(in);
  }
  out.push_back(rb);  // the model's rebound angle also without rebound-angle data
  return out;
}

}  // namespace luding::io
