#include "cases.hpp"

#include <cmath>

#include "model/damping.hpp"

namespace luding::bench {

namespace {
constexpr double kRadius = 1e-3;     // [m]
constexpr double kDensity = 2000.0;  // [kg/m³]
constexpr double kK1 = 1000.0;       // [N/m]
}  // namespace

Case make_case(const std::string& name, const std::string& description, bool wall, double kp_ratio, double kc_ratio,
               double restitution, double v0, double cdf, double f0) {
  Case c{name, description, {}, {}, true};
  const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  c.scene.pair.m_eff = wall ? m : 0.5 * m;  // model.md §1
  c.scene.pair.r_eff = wall ? kRadius : 0.5 * kRadius;
  c.scene.approach_speed = v0;
  model::LawParams& p = c.law;
  p.k1 = kK1;
  p.kp = kp_ratio * kK1;
  p.kc = kc_ratio * kK1;
  p.phi_f = 0.05;
  p.f0 = f0;
  p.a12 = 2.0 * c.scene.pair.r_eff;
  p.delta_c = (cdf - 1.0) * (wall ? kRadius : 2.0 * kRadius);  // eq. (8)
  p.gamma_n = restitution < 1.0 ? model::gamma_from_restitution(restitution, c.scene.pair.m_eff, p.k1) : 0.0;
  // eq. (12), solid spheres: lever R/I = 1/(0.4 m R), m_t = 1/(1/m* + Σ R²/I).
  model::Tangential& t = c.scene.tangential;
  t.k_t = p.k1;
  t.gamma_t = p.gamma_n;
  t.lever_i = 1.0 / (0.4 * m * kRadius);
  t.lever_j = wall ? 0.0 : t.lever_i;
  t.m_t = 1.0 / (1.0 / c.scene.pair.m_eff + (t.lever_i + t.lever_j) * kRadius);
  return c;
}

std::vector<Case> standard_cases() {
  std::vector<Case> c;
  // v* = δ* ω1 = 0.966 m/s for the sphere pair (δ* = 62.5 µm, ω1 = 15451 1/s).
  c.push_back(make_case("adhesive", "head-on, kc/k1 = 0.5, undamped: load, unload, adhesive, separation", false, 5, 0.5,
                        1.0, 0.5));
  c.push_back(make_case("sticking", "kc/k1 = 2, v0 = 0.85 m/s: unloading turns above δmin, orbit on the first line",
                        false, 5, 2.0, 1.0, 0.85));
  c.push_back(
      make_case("beyond_delta_star", "kc/k1 = 0.5, v0 = 5 m/s > v*: kp line (elastic core)", false, 5, 0.5, 1.0, 5.0));
  c.push_back(
      make_case("damped_wall", "sphere on a wall, e = 0.7 damping, kc/k1 = 0.2, v0 = 0.3 m/s", true, 5, 0.2, 0.7, 0.3));
  c.push_back(make_case("adhesive_reload",
                        "kc/k1 = 2, e = 0.95, v0 = 0.5 m/s: turn on the adhesive branch, "
                        "damped reloading on the reset line, rest",
                        false, 5, 2.0, 0.95, 0.5));
  c.push_back(make_case("kc0", "kc = 0, v0 = 0.5 m/s: e = sqrt(k1/k2), force-free dent", false, 5, 0.0, 1.0, 0.5));
  c.push_back(make_case("f0_range", "f0 = -2e-4 N with the non-contact ramp (cdf = 1.01), kc = 0, v0 = 0.05 m/s", false,
                        5, 0.0, 1.0, 0.05, 1.01, -2e-4));
  Case ob = make_case("oblique", "30 degrees on a wall, mu = 0.3, e = 0.8, kc/k1 = 0.5, v0 = 0.5 m/s", true, 5, 0.5,
                      0.8, 0.5);
  ob.scene.angle_deg = 30.0;
  ob.scene.tangential.mu = 0.3;
  ob.head_on = false;
  c.push_back(ob);
  return c;
}

}  // namespace luding::bench
