#include "closed_forms.hpp"

#include <cmath>

namespace luding::analytic::closed {

using model::AbovePlasticLimit;
using model::LawParams;

double omega1(const LawParams& p, double m) { return std::sqrt(p.k1 / m); }
double v_star(const LawParams& p, double m) { return model::delta_star(p) * omega1(p, m); }

double delta_max(const LawParams& p, double m, double v0) { return v0 / omega1(p, m); }
double time_to_peak(const LawParams& p, double m) { return 0.5 * M_PI / omega1(p, m); }
double k2_after(const LawParams& p, double m, double v0) { return p.k1 + (p.kp - p.k1) * v0 / v_star(p, m); }

double e_kc0(const LawParams& p, double m, double v0) { return std::sqrt(p.k1 / k2_after(p, m, v0)); }

double contact_time_kc0(const LawParams& p, double m, double v0) {
  const double k2 = k2_after(p, m, v0), e = std::sqrt(p.k1 / k2);
  const double d0 = (1.0 - p.k1 / k2) * delta_max(p, m, v0);
  return 0.5 * M_PI * (1.0 / omega1(p, m) + std::sqrt(m / k2)) + d0 / (e * v0);
}

namespace {
// e² of a loop closed on the line (k2, δmax): k1/k2 − kc (k2 − k1)²/(k1 k2 (k2 + kc)).
double e2_line(const LawParams& p, double k2) {
  return p.k1 / k2 - p.kc * (k2 - p.k1) * (k2 - p.k1) / (p.k1 * k2 * (k2 + p.kc));
}
}  // namespace

double e2_below(const LawParams& p, double m, double v0) { return e2_line(p, k2_after(p, m, v0)); }

double v_s1(const LawParams& p, double m) { return v_star(p, m) * p.k1 * (p.k1 + p.kc) / (p.kc * (p.kp - p.k1)); }

double above_bracket(const LawParams& p) {
  return (1.0 - p.k1 / p.kp) + p.kc * (p.kp - p.k1) * (p.kp - p.k1) / (p.k1 * p.kp * (p.kp + p.kc));
}

double e2_above(const LawParams& p, double m, double v0) {
  if (p.conv.above_plastic_limit == AbovePlasticLimit::k1_unbounded) return e2_line(p, p.kp);
  const double r = v_star(p, m) / v0;
  return 1.0 - r * r * above_bracket(p);
}

double v_r2(const LawParams& p, double m) { return v_star(p, m) * std::sqrt(above_bracket(p)); }

double e2_undamped(const LawParams& p, double m, double v0) {
  return v0 <= v_star(p, m) ? e2_below(p, m, v0) : e2_above(p, m, v0);
}

double loop_work(const LawParams& p, double dm) {
  const double k2 = p.k1 + (p.kp - p.k1) * dm / model::delta_star(p);  // eq. (3)
  return 0.5 * p.k1 * dm * dm * (1.0 - p.k1 / k2) +
         p.kc * (k2 - p.k1) * (k2 - p.k1) * dm * dm / (2.0 * k2 * (k2 + p.kc));
}

double delta_max_f0(const LawParams& p, double m, double v0) {
  const double f = std::fabs(p.f0);
  return (f + std::sqrt(f * f + p.k1 * (m * v0 * v0 + f * p.delta_c))) / p.k1;
}

double e2_far(const LawParams& p, double m, double v0) {
  return 1.0 - 2.0 * loop_work(p, delta_max_f0(p, m, v0)) / (m * v0 * v0);
}

bool captured_f0(const LawParams& p, double m, double v0) {
  return loop_work(p, delta_max_f0(p, m, v0)) >= 0.5 * m * v0 * v0;
}

double e_damped_elastic(const LawParams& p, double m) {
  const double eta = p.gamma_n / (2.0 * m), w = omega1(p, m);
  return std::exp(-eta * M_PI / std::sqrt(w * w - eta * eta));
}

double e_t_sliding(double mass_ratio, double mu, double e_n, double angle_deg) {
  return -1.0 + mass_ratio * mu * (1.0 + e_n) / std::tan(angle_deg * M_PI / 180.0);
}

// g_out·t = v_n (tan θ − μ (1 + e_n)) (the impulse over m*), g_out·n = −e_n v_n.
double rebound_angle_sliding_deg(double mu, double e_n, double angle_deg) {
  return std::atan2(std::tan(angle_deg * M_PI / 180.0) - mu * (1.0 + e_n), e_n) * 180.0 / M_PI;
}

}  // namespace luding::analytic::closed
