#include "limits.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>

#include "error.hpp"
#include "json_read.hpp"

namespace luding::io::limits {

double tiny() { return DBL_MIN / DBL_EPSILON; }
double huge() { return DBL_MAX * DBL_EPSILON; }

namespace {
std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// log10_s: the scale's decimal logarithm, summed from its factors so that it cannot under/overflow.
void in_window(const std::string& path, const char* what, double log10_s, const std::string& formula) {
  if (log10_s >= std::log10(tiny()) && log10_s <= std::log10(huge())) return;
  throw InputError(path, std::string(what) + " " + formula + " = 1e" + number(log10_s) + " is outside [" +
                             number(tiny()) + ", " + number(huge()) +
                             "], the range double precision resolves (docs/cli.md \"Limits\")");
}
}  // namespace

double velocity(const std::string& path, double v) {
  if (!(v > 0.0 && v <= kMaxVelocity))
    throw InputError(path, "must be in (0, " + number(kMaxVelocity) + "] m/s, got " + number(v));
  return v;
}

void check_law(const model::LawParams& law, const std::string& contact_path) {
  auto normal = [&](const char* symbol, double x, bool zero_ok) {
    if ((zero_ok && x == 0.0) || std::isnormal(x)) return;
    throw InputError(contact_path, std::string("derived ") + symbol + " = " + number(x) +
                                       " is not a normal double (magnitudes below 2.2e-308 lose their precision)");
  };
  normal("k1", law.k1, false);
  normal("kp", law.kp, false);
  normal("kc", law.kc, true);
  normal("f0", law.f0, true);
  normal("gamma_n", law.gamma_n, true);
}

void check_collision(const model::LawParams& law, const model::Pair& pair, double v, const std::string& path) {
  const double lm = std::log10(pair.m_eff), lk = std::log10(law.k1), lv = std::log10(v);
  in_window(path, "impact energy", std::log10(0.5) + lm + 2 * lv, "m* v^2/2");
  in_window(path, "overlap scale", lv + 0.5 * (lm - lk), "v sqrt(m*/k1)");
  in_window(path, "force scale", lv + 0.5 * (lm + lk), "v sqrt(m* k1)");
  in_window(path, "time scale", 0.5 * (lm - lk), "sqrt(m*/k1)");
}

void check_case(const Case& c, const std::string& path) {
  check_law(c.law, join_path(path, "contact"));
  if (!(std::isfinite(c.pair.m_eff) && c.pair.m_eff > 0.0)) return;  // curve: no inertia, no collision
  if (c.scene.approach_speed > 0.0)
    check_collision(c.law, c.pair, c.scene.approach_speed, join_path(path, "impact.velocity"));
  if (c.sweep_velocities.empty()) return;
  const auto [lo, hi] = std::minmax_element(c.sweep_velocities.begin(), c.sweep_velocities.end());
  check_collision(c.law, c.pair, *lo, join_path(path, "sweep.velocities (slowest)"));
  check_collision(c.law, c.pair, *hi, join_path(path, "sweep.velocities (fastest)"));
}

}  // namespace luding::io::limits
