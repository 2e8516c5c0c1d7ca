#include "limits.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>
#include <vector>

#include "error.hpp"
#include "fit/text.hpp"
#include "json_read.hpp"
#include "model/parameter_table.hpp"
#include "model/time_step.hpp"
#include "target.hpp"

namespace luding::io::limits {

double tiny() { return DBL_MIN / DBL_EPSILON; }
double huge() { return DBL_MAX * DBL_EPSILON; }

namespace {
std::string number(double x) { return fit::num(x, 6); }

// log10_s: the scale's decimal logarithm, summed from its factors so that it cannot under/overflow.
void in_window(const std::string& path, const char* what, double log10_s, const std::string& formula) {
  if (log10_s >= std::log10(tiny()) && log10_s <= std::log10(huge())) return;
  const double e = std::floor(log10_s);
  const std::string value = number(std::round(10 * std::pow(10.0, log10_s - e)) / 10) + "e" + number(e);
  throw InputError(path, std::string(what) + " " + formula + " = " + value + " is outside [" + number(tiny()) + ", " +
                             number(huge()) + "], the range double precision resolves (docs/cli.md \"Limits\")");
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

double max_damping_ratio() { return 1.0 / std::sqrt(DBL_EPSILON); }

namespace {
void check_pull_off(const model::LawParams& law, const model::Pair& pair, double v, const std::string& path) {
  const double kappa = std::fabs(law.f0) / (v * std::sqrt(pair.m_eff * law.k1));
  if (law.f0 != 0.0 && kappa < DBL_EPSILON)
    throw InputError(path, "pull-off force over the impact force scale |f0| / (v sqrt(m* k1)) = " + number(kappa) +
                               " is below eps: f0 is below the resolution of the contact force and changes "
                               "nothing the result can show; give " +
                               model::row("f0").name + " = 0 (docs/cli.md \"Limits\")");
  if (kappa > kMaxPullOffRatio)
    throw InputError(path, "pull-off force over the impact force scale |f0| / (v sqrt(m* k1)) = " + number(kappa) +
                               " exceeds " + number(kMaxPullOffRatio) +
                               ": the f0 well is ~kappa^2 deeper than the "
                               "impact energy, more than the energy accounts resolve (docs/cli.md \"Limits\")");
}

void check_damping(const Case& c, const std::string& path) {
  const std::string p = join_path(path, "contact");
  const double zeta = c.law.gamma_n / (2.0 * std::sqrt(c.pair.m_eff * c.law.k1));
  if (zeta > max_damping_ratio())
    throw InputError(p, "damping ratio gamma_n / (2 sqrt(m* k1)) = " + number(zeta) +
                            " exceeds 1/sqrt(eps) = " + number(max_damping_ratio()) + " (docs/cli.md \"Limits\")");
  const model::Tangential& t = c.scene.tangential;
  const bool oblique = !c.scene.head_on() || !c.sweep_angles.angles_deg.empty();  // an angle sweep too
  if (!oblique || !(t.gamma_t > 0.0)) return;
  const double zeta_t = t.gamma_t / (2.0 * std::sqrt(t.m_t * t.k_t));
  if (zeta_t > kMaxTangentialDampingRatio)
    throw InputError(p, "oblique impact: tangential damping ratio gamma_t / (2 sqrt(m_t k_t)) = " + number(zeta_t) +
                            " exceeds " + number(kMaxTangentialDampingRatio) + " (docs/cli.md \"Limits\")");
}
}  // namespace

void check_solver(const Case& c, const std::string& path) {
  if (c.solver.method.family != engine::MethodFamily::verlet || !(c.pair.m_eff > 0.0)) return;
  const double w = std::sqrt(c.law.kp / c.pair.m_eff);
  const double zeta = c.law.gamma_n / (2.0 * std::sqrt(c.pair.m_eff * c.law.kp));
  const double limit = 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;  // largest stable dt
  const double dt = model::fixed_step(c.solver.dt, c.solver.steps_per_period, c.pair.m_eff, c.law.kp);  // as verlet.cpp
  const double t_c = model::contact_period(c.pair.m_eff, c.law.kp);  // contact time on the kp line
  if (dt < DBL_EPSILON * t_c)
    throw InputError(join_path(path, c.solver.dt > 0.0 ? "solver.dt" : "solver.steps_per_period"),
                     "verlet step dt = " + number(dt) +
                         " s is below eps pi sqrt(m*/kp) = " + number(DBL_EPSILON * t_c) +
                         " s: t + dt would not advance the time of a contact (docs/cli.md \"Limits\")");
  if (dt < limit) return;
  throw InputError(join_path(path, c.solver.dt > 0.0 ? "solver.dt" : "solver.steps_per_period"),
                   "verlet step dt = " + number(dt) +
                       " s is not below its stability limit 2 (sqrt(1 + zeta^2) - "
                       "zeta) / sqrt(kp/m*) = " +
                       number(limit) + " s (docs/cli.md \"Limits\")");
}

namespace {
void check_sigma(double value, double sigma, const std::string& path) {
  const double floor = std::fmax(DBL_MIN, DBL_EPSILON * std::fabs(value));
  if (sigma >= floor) return;
  throw InputError(join_path(path, "sigma"), "must be at least eps |value| = " + number(floor) +
                                                 " (below the value's "
                                                 "double resolution; its chi^2 term would overflow), got " +
                                                 number(sigma));
}
}  // namespace

void check_target(const Target& t) {
  for (std::size_t i = 0; i < t.restitution.size(); ++i) {
    const std::string p = join_path("targets.restitution", i);
    velocity(join_path(p, "velocity"), t.restitution[i].velocity);
    check_sigma(t.restitution[i].value, t.restitution[i].sigma, p);
  }
  for (std::size_t i = 0; i < t.contact_time.size(); ++i) {
    const std::string p = join_path("targets.contact_time", i);
    velocity(join_path(p, "velocity"), t.contact_time[i].velocity);
    check_sigma(t.contact_time[i].value, t.contact_time[i].sigma, p);
  }
  for (std::size_t i = 0; i < t.pull_off.size(); ++i)
    check_sigma(t.pull_off[i].value, t.pull_off[i].sigma, join_path("targets.pull_off", i));
}

void check_case(const Case& c, const std::string& path) {
  check_law(c.law, join_path(path, "contact"));
  if (!(std::isfinite(c.pair.m_eff) && c.pair.m_eff > 0.0)) return;  // curve: no inertia, no collision
  check_damping(c, path);
  check_solver(c, path);
  std::vector<std::pair<double, std::string>> speeds;
  if (c.scene.approach_speed > 0.0) speeds.emplace_back(c.scene.approach_speed, join_path(path, "impact.velocity"));
  if (!c.sweep_velocities.empty()) {
    const auto [lo, hi] = std::minmax_element(c.sweep_velocities.begin(), c.sweep_velocities.end());
    speeds.emplace_back(*lo, join_path(path, "sweep.velocities (slowest)"));
    speeds.emplace_back(*hi, join_path(path, "sweep.velocities (fastest)"));
  }
  for (const auto& [v, p] : speeds) {
    check_collision(c.law, c.pair, v, p);
    check_pull_off(c.law, c.pair, v, p);
  }
}

}  // namespace luding::io::limits
