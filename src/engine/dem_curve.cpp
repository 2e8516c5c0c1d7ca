// engine::dem_curve (curve.hpp): a DEM code's routine along a prescribed overlap path.
#include <algorithm>
#include <cmath>

#include "curve.hpp"

namespace luding::engine {

namespace {
double leg_steps(double a, double b, double step) { return std::max(1.0, std::round(std::fabs(b - a) / step)); }
}  // namespace

double dem_curve_calls(const std::vector<double>& path, double step) {
  double calls = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) calls += leg_steps(path[i], path[i + 1], step);
  return calls;
}

void dem_curve(const dem::Params& p, const std::vector<double>& path, double step,
               const std::function<void(const DemPoint&)>& sink) {
  dem::State st;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double a = path[i], b = path[i + 1];
    const double n = leg_steps(a, b, step);
    for (long k = 1; k <= long(n); ++k) {
      const double delta = a + (b - a) * (double(k) / n);
      const dem::Force f = dem::contact_force(p, st, delta, 0.0);  // quasi-static: δ' = 0
      st = f.next;
      sink({delta, f.force, st.delta_max});
    }
  }
}

}  // namespace luding::engine
