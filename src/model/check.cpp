#include "check.hpp"

#include <cmath>

namespace luding::model {

namespace {
bool finite_above(double x, double low) { return std::isfinite(x) && x > low; }
bool finite_at_least(double x, double low) { return std::isfinite(x) && x >= low; }
}  // namespace

const char* law_violation(const LawParams& p) {
  // One branch-free test first (this runs on every collision, twice with the engine's dispatch):
  // x > low && x < ∞ is false for NaN and ±∞. The messages only when it fails.
  const bool ok = (p.k1 > 0.0) & (p.k1 < INFINITY) & (p.kp > p.k1) & (p.kp < INFINITY) & (p.kc >= 0.0) &
                  (p.kc < INFINITY) & (p.phi_f > 0.0) & (p.phi_f < INFINITY) & (p.a12 > 0.0) & (p.a12 < INFINITY) &
                  (p.f0 <= 0.0) & (p.f0 > -INFINITY) & (p.delta_c >= 0.0) & (p.delta_c < INFINITY) &
                  (p.gamma_n >= 0.0) & (p.gamma_n < INFINITY);
  if (ok) return nullptr;
  if (!finite_above(p.k1, 0.0)) return "needs a finite k1 > 0";
  if (!finite_above(p.kp, p.k1)) return "needs a finite kp > k1";
  if (!finite_at_least(p.kc, 0.0)) return "needs a finite kc >= 0";
  if (!finite_above(p.phi_f, 0.0)) return "needs a finite phi_f > 0";
  if (!finite_above(p.a12, 0.0)) return "needs a finite a12 > 0";
  if (!(std::isfinite(p.f0) && p.f0 <= 0.0)) return "needs a finite f0 <= 0";
  if (!finite_at_least(p.delta_c, 0.0)) return "needs a finite delta_c >= 0";
  if (!finite_at_least(p.gamma_n, 0.0)) return "needs a finite gamma_n >= 0";
  return nullptr;
}

const char* scene_violation(const Scene& s) {
  if (!finite_above(s.pair.m_eff, 0.0)) return "needs a finite m_eff > 0";
  if (!finite_above(s.approach_speed, 0.0)) return "needs a finite approach_speed > 0";
  return nullptr;
}

}  // namespace luding::model
