#pragma once
// Closed-form forward models for testing the fit core without an engine: the undamped head-on
// results of model.md §4 (f0 = 0, cdf = 1, kp_line) and the quasi-static pull-off of eq. (5).
#include <cmath>
#include <memory>
#include <utility>

#include "fit/problem.hpp"
#include "model/params.hpp"

namespace closed_form {

using luding::model::LawParams;

// model.md §4: e² below v* (k2 from eq. 3 at δmax = v0/ω1) and beyond v* (kp_line); e = 0
// when e² ≤ 0 (the pair sticks).
inline double restitution_sq(const LawParams& p, double m, double v0) {
  const double v_star = luding::model::delta_star(p) * std::sqrt(p.k1 / m);
  const double k1 = p.k1, kp = p.kp, kc = p.kc;
  if (v0 <= v_star) {
    const double k2 = k1 + (kp - k1) * v0 / v_star;
    return k1 / k2 - kc * (k2 - k1) * (k2 - k1) / (k1 * k2 * (k2 + kc));
  }
  const double bracket = (1.0 - k1 / kp) + kc * (kp - k1) * (kp - k1) / (k1 * kp * (kp + kc));
  return 1.0 - (v_star / v0) * (v_star / v0) * bracket;
}
inline double restitution(const LawParams& p, double m, double v0) {
  return std::sqrt(std::max(0.0, restitution_sq(p, m, v0)));
}

// model.md §4, kc = 0 and v0 ≤ v*: (π/2)(1/ω1 + 1/ω2) + δ0/(e v0).
inline double contact_time(const LawParams& p, double m, double v0) {
  const double w1 = std::sqrt(p.k1 / m);
  const double v_star = luding::model::delta_star(p) * w1;
  const double k2 = p.k1 + (p.kp - p.k1) * v0 / v_star;
  const double e = std::sqrt(p.k1 / k2), d0 = (1.0 - p.k1 / k2) * v0 / w1;
  return M_PI / 2.0 * (1.0 / w1 + 1.0 / std::sqrt(k2 / m)) + d0 / (e * v0);
}

// eq. (5): −kc δmin after loading to force F (k1 line below δ*, kp line beyond).
inline double pull_off(const LawParams& p, double force) {
  const double ds = luding::model::delta_star(p);
  const double dmax = force <= p.k1 * ds ? force / p.k1 : ds + (force - p.k1 * ds) / p.kp;
  const double k2 = dmax < ds ? p.k1 + (p.kp - p.k1) * dmax / ds : p.kp;
  const double d0 = (1.0 - p.k1 / k2) * std::min(dmax, ds);
  return -p.kc * k2 * d0 / (k2 + p.kc);
}

enum class Kind { restitution, contact_time, pull_off };

class Residual : public luding::fit::Residual {
 public:
  Residual(Kind k, double m, double x, double value, double sigma, int index)
      : luding::fit::Residual(datum(k, x, value, sigma, index)), kind_(k), m_(m), x_(x) {}
  double model(const LawParams& p) const override {
    switch (kind_) {
      case Kind::restitution: return restitution(p, m_, x_);
      case Kind::contact_time: return contact_time(p, m_, x_);
      case Kind::pull_off: return pull_off(p, x_);
    }
    return NAN;
  }
  std::pair<double, double> attainable() const override {
    if (kind_ == Kind::restitution) return {0.0, 1.0};
    if (kind_ == Kind::pull_off) return {-INFINITY, 0.0};
    return {0.0, INFINITY};
  }

 private:
  static luding::fit::Datum datum(Kind k, double x, double value, double sigma, int index) {
    using luding::fit::Abscissa, luding::fit::Quantity;
    const Quantity names[] = {Quantity::restitution, Quantity::contact_time, Quantity::pull_off};
    return {names[static_cast<int>(k)], index, value, sigma,
            k == Kind::pull_off ? Abscissa::preload_force : Abscissa::velocity, x};
  }
  Kind kind_;
  double m_, x_;
};

// Two spheres R = 1 mm, ρ = 2000 kg/m³: m* = m/2, a12 = 2R* = R.
constexpr double radius = 1e-3;
inline double m_eff() { return 0.5 * 2000.0 * 4.0 / 3.0 * M_PI * radius * radius * radius; }

inline LawParams truth(double k1, double kp, double kc, double phi_f) {
  LawParams p;
  p.k1 = k1;
  p.kp = kp;
  p.kc = kc;
  p.phi_f = phi_f;
  p.a12 = radius;
  return p;
}

}  // namespace closed_form
