#include "reference.hpp"

#include <cmath>

namespace luding::bench {

namespace {
using LD = long double;

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Time from the loading peak down the k2 line (harmonic about δ0, ω2) to δmin, then up the
// hyperbolic adhesive branch (m δ'' = kc δ) to δ = 0; kc = 0: uniform drift through the dent.
LD unload_and_separate(LD m, LD k2, LD kc, LD d0, LD amp, LD& v_exit) {
  const LD w2 = std::sqrt(k2 / m);
  const LD dmin = k2 * d0 / (k2 + kc);                  // eq. (5)
  const LD t_line = std::acos((dmin - d0) / amp) / w2;  // from the peak δ0 + amp
  const LD v = amp * w2 * std::sin(w2 * t_line);        // outward speed at δmin
  if (kc == 0) {
    v_exit = v;
    return t_line + dmin / v;
  }
  const LD wc = std::sqrt(kc / m);
  v_exit = std::sqrt(v * v - wc * wc * dmin * dmin);  // ½δ'² − ½ωc²δ² is conserved
  return t_line + std::atanh(dmin * wc / v) / wc;
}

// model.md §4, undamped head-on, f0 = 0: below v*, the loading quarter period then the line.
ClosedForm below_plastic_limit(const Case& c) {
  const model::LawParams& p = c.law;
  const LD m = c.scene.pair.m_eff, k1 = p.k1, kp = p.kp, kc = p.kc, v0 = c.scene.approach_speed;
  const LD w1 = std::sqrt(k1 / m), ds = LD(p.kp) / (kp - k1) * p.phi_f * p.a12;  // eq. (2)
  const LD dmax = v0 / w1;
  const LD k2 = k1 + (kp - k1) * dmax / ds, d0 = (1 - k1 / k2) * dmax;  // eq. (3), (4)
  ClosedForm f;
  f.max_overlap = double(dmax);
  const LD low = 2 * d0 - dmax, dmin = k2 * d0 / (k2 + kc);
  if (low > dmin) {  // docs/exact-solver.md §3: sticking on the first line, its lower turning point above δmin
    f.stuck = true;
    f.orbit_low = double(low);
    f.orbit_high = double(dmax);
    return f;
  }
  LD v_exit = 0;
  const LD t = unload_and_separate(m, k2, kc, d0, dmax - d0, v_exit);
  f.restitution = double(v_exit / v0);
  f.contact_time = double(std::acos(LD(-1)) / 2 / w1 + t);
  return f;
}

// v0 > v*, kp_line: loading to δ*, the kp line through δ* (harmonic about δ0* = φf a12), down
// to δmin*, adhesive branch.
ClosedForm beyond_plastic_limit(const Case& c) {
  const model::LawParams& p = c.law;
  const LD m = c.scene.pair.m_eff, k1 = p.k1, kp = p.kp, kc = p.kc, v0 = c.scene.approach_speed;
  const LD w1 = std::sqrt(k1 / m), wp = std::sqrt(kp / m);
  const LD ds = kp / (kp - k1) * p.phi_f * p.a12, d0 = LD(p.phi_f) * p.a12;
  const LD t1 = std::asin(ds * w1 / v0) / w1;
  const LD v1 = std::sqrt(v0 * v0 - w1 * w1 * ds * ds);
  const LD amp = std::sqrt((ds - d0) * (ds - d0) + v1 * v1 / (wp * wp));
  const LD t_up = std::acos((ds - d0) / amp) / wp;
  LD v_exit = 0;
  const LD t_down = unload_and_separate(m, kp, kc, d0, amp, v_exit);
  ClosedForm f;
  f.max_overlap = double(d0 + amp);
  f.restitution = double(v_exit / v0);
  f.contact_time = double(t1 + t_up + t_down);
  return f;
}

// f0 < 0 with the non-contact ramp, kc = 0, below δ*: e_far² = 1 − 2W/(m* v0²) and δmax
// (model.md §4); no contact time (not needed: the other cases pin it).
ClosedForm pull_off(const Case& c) {
  const model::LawParams& p = c.law;
  const LD m = c.scene.pair.m_eff, k1 = p.k1, kp = p.kp, v0 = c.scene.approach_speed, f0 = std::fabs(LD(p.f0));
  const LD ds = kp / (kp - k1) * p.phi_f * p.a12;
  const LD dmax = (f0 + std::sqrt(f0 * f0 + k1 * (m * v0 * v0 + f0 * p.delta_c))) / k1;
  const LD k2 = k1 + (kp - k1) * dmax / ds;
  const LD w = LD(0.5) * k1 * dmax * dmax * (1 - k1 / k2);  // loop area W(δmax), kc = 0
  ClosedForm f;
  f.max_overlap = double(dmax);
  f.restitution = double(std::sqrt(1 - 2 * w / (m * v0 * v0)));
  return f;
}
}  // namespace

std::optional<ClosedForm> closed_form(const Case& c) {
  const model::LawParams& p = c.law;
  if (!c.head_on || p.gamma_n != 0.0 || p.viscous.on || c.name == "adhesive_reload") return std::nullopt;
  if (p.f0 != 0.0) return p.kc == 0.0 ? std::optional<ClosedForm>(pull_off(c)) : std::nullopt;
  const double v_star = model::delta_star(p) * std::sqrt(p.k1 / c.scene.pair.m_eff);
  return c.scene.approach_speed <= v_star ? below_plastic_limit(c) : beyond_plastic_limit(c);
}

Errors compare(const model::CollisionResult& r, const model::CollisionResult& ref) {
  ClosedForm f;
  f.stuck = ref.stuck;
  f.restitution = ref.restitution;
  f.contact_time = ref.contact_time;
  f.max_overlap = ref.max_overlap;
  if (ref.orbit) f.orbit_low = ref.orbit_low, f.orbit_high = ref.orbit_high;
  Errors e = compare(r, f);
  if (ref.stuck && !ref.orbit && e.same_outcome) {
    if (r.orbit)
      e.same_outcome = false, e.tc = 1.0;
    else
      e.tc = std::fabs(r.rest_overlap - ref.rest_overlap) / ref.max_overlap;
    e.combined = std::fmax(e.combined, e.tc);
  }
  return e;
}

Errors compare(const model::CollisionResult& r, const ClosedForm& ref) {
  Errors e;
  e.same_outcome = r.stuck == ref.stuck && (!ref.stuck || r.orbit == std::isfinite(ref.orbit_low));
  if (!e.same_outcome) {
    e.e = e.tc = e.dmax = e.combined = 1.0;
    return e;
  }
  if (!ref.stuck) {
    e.e = std::isnan(ref.restitution) ? 0.0 : rel(r.restitution, ref.restitution);
    e.tc = std::isnan(ref.contact_time) ? 0.0 : rel(r.contact_time, ref.contact_time);
  } else if (std::isfinite(ref.orbit_low)) {
    e.tc =
        std::fmax(std::fabs(r.orbit_low - ref.orbit_low), std::fabs(r.orbit_high - ref.orbit_high)) / ref.max_overlap;
  }
  e.dmax = std::isnan(ref.max_overlap) ? 0.0 : rel(r.max_overlap, ref.max_overlap);
  e.combined = std::fmax(e.e, std::fmax(e.tc, e.dmax));
  return e;
}

}  // namespace luding::bench
