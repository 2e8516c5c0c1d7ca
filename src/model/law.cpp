#include "law.hpp"

#include <cmath>

#include "switching.hpp"

namespace luding::model {

Line unloading_line(const LawParams& p, double delta_max) {
  const double ds = delta_star(p);
  const bool beyond = delta_max >= ds;
  if (beyond && p.conv.above_plastic_limit == AbovePlasticLimit::kp_line) {
    // A1 kp_line: the line through (δ*, k1 δ*) with slope kp; δ0* = φf a12 (eq. 4).
    return {p.kp, (p.kp - p.k1) / p.kp * ds, p.kp - p.k1};
  }
  // eq. (3), (4) with δ0 = (k2 − k1)/k2 δmax, k2 − k1 formed without cancellation: for kp/k1 → 1
  // the textbook (1 − k1/k2) δmax loses all digits of δ0 (and of δmin, eq. 5).
  const double dk = beyond ? p.kp - p.k1 : (p.kp - p.k1) * (delta_max / ds);
  const double k2 = beyond ? p.kp : p.k1 + dk;
  return {k2, dk / k2 * delta_max, dk};
}

double delta_min(const LawParams& p, const Line& l) { return l.k2 * l.delta0 / (l.k2 + p.kc); }

double consistent_reset(const LawParams& p, double delta) {
  const double ds = delta_star(p);
  if (p.conv.above_plastic_limit == AbovePlasticLimit::k1_unbounded) {
    const double m = (p.kp + p.kc) * delta / (p.kp - p.k1);  // k2 = kp beyond δ*
    if (m >= ds) return m;
  }
  // Root of (kp−k1)/δ* m² − (kp−k1)/δ* m δ − (k1 + kc) δ = 0 (line through (δ, −kc δ)).
  const double c = 4.0 * (p.k1 + p.kc) * delta * ds / (p.kp - p.k1);
  return 0.5 * (delta + std::sqrt(delta * delta + c));
}

double fixed_k2_reset(const LawParams& p, const Line& current, double delta) {
  // k2 − k1 from the line, not k2 − k1 in floats (zero once dk < ulp(k1): δmax' = inf).
  return (current.k2 + p.kc) * delta / current.dk;
}

double adhesive_reset(const LawParams& p, const History& h, double delta) {
  switch (p.conv.adhesive_reset) {
    case AdhesiveReset::consistent: return consistent_reset(p, delta);
    case AdhesiveReset::fixed_k2: {  // dk = 0 (δmax underflows δ*): the elastic line, no dent
      const Line l = unloading_line(p, h.delta_max);
      return l.dk > 0.0 ? fixed_k2_reset(p, l, delta) : h.delta_max;
    }
    case AdhesiveReset::none: return h.delta_max;
  }
  return h.delta_max;
}

namespace {
// Branch of a point on the line (not at a new peak): kp line beyond δ*, or the k2 line.
Branch line_branch(const LawParams& p, double delta_max, double delta) {
  const bool kp_line = p.conv.above_plastic_limit == AbovePlasticLimit::kp_line;
  return (kp_line && delta_max >= delta_star(p) && delta > delta_star(p)) ? Branch::plastic_limit : Branch::unloading;
}
}  // namespace

HysteresisResult hysteretic_force(const LawParams& p, const History& h, double delta) {
  HysteresisResult r;
  if (!(delta > 0.0)) return r;  // open contact: history cleared (eq. 6)
  const bool peak = delta >= h.delta_max;
  r.next.delta_max = peak ? delta : h.delta_max;  // eq. (6): δmax ← max(δmax, δ) first
  r.peak = peak;
  const Line l = unloading_line(p, r.next.delta_max);
  const double on_line = l.k2 * (delta - l.delta0);
  if (on_line > -p.kc * delta) {  // eq. (5): above the adhesive branch
    r.force = on_line;
    const Branch on = line_branch(p, r.next.delta_max, delta);
    r.branch = (peak && on == Branch::unloading) ? Branch::loading : on;
    return r;
  }
  r.force = -p.kc * delta;
  r.branch = p.kc > 0.0 ? Branch::adhesive : Branch::free;
  r.next.delta_max = adhesive_reset(p, r.next, delta);
  return r;
}

double non_contact_force(const LawParams& p, double delta) {
  if (delta > 0.0 || p.delta_c <= 0.0 || delta <= -p.delta_c) return 0.0;
  return p.f0 * (1.0 + delta / p.delta_c);
}

double total_normal_force(const LawParams& p, double f_hys, double delta, double delta_dot, double gamma_n) {
  if (!(delta > 0.0)) return non_contact_force(p, delta);
  const double f = f_hys + gamma_n * delta_dot + p.f0;  // eq. (7), −γ v_n = γ δ'
  if (clipping(p) && f < 0.0) return 0.0;
  return f;
}

}  // namespace luding::model
