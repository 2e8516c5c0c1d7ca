#pragma once
// Shared pieces of the numerical stress suite: SI scenes (sphere–wall, sphere–sphere), one run
// of a method with its CPU time and any refusal, the comparison of two results, and the closed
// forms of docs/model.md §4 that give a third, independent answer.
#include <cmath>
#include <ctime>
#include <stdexcept>
#include <string>

#include "engine/collide.hpp"
#include "model/collision.hpp"
#include "model/damping.hpp"
#include "model/params.hpp"

namespace stress {

using namespace luding;

// Geometry of the grid: glass-like beads R = 1 mm (and 2 mm), ρ = 2000 kg/m³, k1 = 1000 N/m,
// cdf = 1.01 (model.md §2 default) when the non-contact force is on.
struct Geometry {
  bool wall = true;
  model::Pair pair;
  double delta_c = 0.0;  // (cdf − 1)(R_i + R_j), wall (cdf − 1) R_i (eq. 8)
};
inline double sphere_mass(double r) { return 2000.0 * 4.0 / 3.0 * M_PI * r * r * r; }
inline Geometry sphere_wall() { return {true, {sphere_mass(1e-3), 1e-3}, 0.01 * 1e-3}; }
inline Geometry sphere_sphere() {
  const double mi = sphere_mass(1e-3), mj = sphere_mass(2e-3);
  return {false, {mi * mj / (mi + mj), 1e-3 * 2e-3 / 3e-3}, 0.01 * 3e-3};  // §1: m*, R*
}

struct Point {
  double kp_ratio = 5, kc_ratio = 0, phi_f = 0.05, v0 = 0.1, e = 1.0;
  bool f0 = false;  // f0 = −0.2 k1 δc with the non-contact range on
  Geometry g = sphere_wall();
  model::Conventions conv;
};

inline model::LawParams law(const Point& x) {
  model::LawParams p;
  p.k1 = 1000.0;
  p.kp = x.kp_ratio * p.k1;
  p.kc = x.kc_ratio * p.k1;
  p.phi_f = x.phi_f;
  p.a12 = 2.0 * x.g.pair.r_eff;  // a12 = 2R* (eq. 2)
  p.conv = x.conv;
  if (x.f0) {
    p.delta_c = x.g.delta_c;
    p.f0 = -0.2 * p.k1 * p.delta_c;  // equilibrium overlap |f0|/k1 = δc/5
  }
  p.gamma_n = model::gamma_from_restitution(x.e, x.g.pair.m_eff, p.k1);  // eq. (10)
  return p;
}

inline model::Scene scene(const Point& x) {
  model::Scene s;
  s.pair = x.g.pair;
  s.approach_speed = x.v0;
  return s;
}

struct Run {
  bool ok = false;
  bool killed = false;       // exceeded the CPU limit (runner.hpp)
  std::string error;         // what() of a refusal
  model::CollisionResult r;  // through runner.hpp: scalars only, no events / trajectory
  long events = 0;
  double cpu_seconds = 0.0;
};

// One collision by `method` with the engine's default tolerances; refusals are recorded.
inline Run run(const model::LawParams& p, const model::Scene& s, const std::string& method) {
  Run out;
  engine::SolverConfig c;
  c.method = *engine::method_by_name(method);
  const std::clock_t t0 = std::clock();
  try {
    out.r = engine::collide(p, s, c);
    out.events = long(out.r.events.size());
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.cpu_seconds = double(std::clock() - t0) / CLOCKS_PER_SEC;
  return out;
}

inline bool all_finite(const model::CollisionResult& r) {
  bool ok = std::isfinite(r.restitution) && std::isfinite(r.max_overlap) && std::isfinite(r.max_force) &&
            std::isfinite(r.residual_overlap) && std::isfinite(r.exit_velocity) && std::isfinite(r.energy.impact) &&
            std::isfinite(r.energy.rebound) && std::isfinite(r.energy.plastic) && std::isfinite(r.energy.viscous) &&
            std::isfinite(r.energy.left);
  if (!r.stuck) ok = ok && std::isfinite(r.contact_time);
  for (const auto& e : r.events) ok = ok && std::isfinite(e.t) && std::isfinite(e.overlap) && std::isfinite(e.force);
  return ok;
}

// The energy the collision really moves: the impact energy plus the work f0 does on the way in
// (½ |f0| δc in the non-contact range, |f0| δmax in contact). When the pair enters slowly and f0
// accelerates it, e² = v_exit²/v0² is the difference of energies of this size divided by the
// impact energy: it loses log10(κ) digits, κ = dynamic / impact (documented ill-conditioning,
// inherent to any engine that measures the exit speed).
inline double dynamic_energy(const model::LawParams& p, const model::CollisionResult& r) {
  return r.energy.impact + std::fabs(p.f0) * (0.5 * p.delta_c + r.max_overlap);
}

// Differences between two results, each relative to its natural scale.
struct Diff {
  bool same_outcome = true;   // stuck flag and orbit/rest kind
  double e2 = 0.0;            // |Δ e²| / κ (e² ∈ [0, 1]; κ = dynamic / impact energy)
  double contact_time = 0.0;  // relative (runs that exit)
  double max_overlap = 0.0;   // relative
  double energy = 0.0;        // max |Δ| of plastic, viscous, left over the dynamic energy
  double kappa = 1.0;
  double worst() const { return std::fmax(std::fmax(e2, contact_time), std::fmax(max_overlap, energy)); }
};

inline double rel(double a, double b) { return std::fabs(a - b) / std::fmax(std::fabs(b), 1e-300); }

// a against the reference b.
inline Diff compare(const model::LawParams& p, const model::CollisionResult& a, const model::CollisionResult& b) {
  Diff d;
  const double dyn = dynamic_energy(p, b);
  d.kappa = dyn / b.energy.impact;
  d.same_outcome = a.stuck == b.stuck && a.orbit == b.orbit;
  d.e2 = std::fabs(a.restitution * a.restitution - b.restitution * b.restitution) / d.kappa;
  if (!a.stuck && !b.stuck) d.contact_time = rel(a.contact_time, b.contact_time);
  d.max_overlap = rel(a.max_overlap, b.max_overlap);
  d.energy =
      std::fmax(std::fabs(a.energy.plastic - b.energy.plastic),
                std::fmax(std::fabs(a.energy.viscous - b.energy.viscous), std::fabs(a.energy.left - b.energy.left))) /
      dyn;
  return d;
}

// docs/model.md §4 (undamped, head-on, f0 = 0, no non-contact range): v* = δ* ω1 and e².
inline double v_star(const model::LawParams& p, double m) { return model::delta_star(p) * std::sqrt(p.k1 / m); }

// e² of §4; ≤ 0 means the pair sticks. kp_line or k1_unbounded above v*.
inline double e2_closed(const model::LawParams& p, double m, double v0) {
  const double vs = v_star(p, m), k1 = p.k1, kp = p.kp, kc = p.kc;
  if (v0 <= vs) {
    const double k2 = k1 + (kp - k1) * v0 / vs;
    return k1 / k2 - kc * (k2 - k1) * (k2 - k1) / (k1 * k2 * (k2 + kc));
  }
  const double loop = (1.0 - k1 / kp) + kc * (kp - k1) * (kp - k1) / (k1 * kp * (kp + kc));
  if (p.conv.above_plastic_limit == model::AbovePlasticLimit::k1_unbounded)
    return k1 / kp - kc * (kp - k1) * (kp - k1) / (k1 * kp * (kp + kc));
  return 1.0 - (vs / v0) * (vs / v0) * loop;
}

// Sticking onset below v* (§4): v_s1 = v* k1 (k1 + kc) / (kc (kp − k1)).
inline double v_stick(const model::LawParams& p, double m) {
  return v_star(p, m) * p.k1 * (p.k1 + p.kc) / (p.kc * (p.kp - p.k1));
}
// Rebound again above v* (kp_line, §4): v_r2 = v* √[(1 − k1/kp) + kc (kp − k1)² / (k1 kp (kp + kc))].
inline double v_rebound(const model::LawParams& p, double m) {
  const double k1 = p.k1, kp = p.kp, kc = p.kc;
  return v_star(p, m) * std::sqrt((1.0 - k1 / kp) + kc * (kp - k1) * (kp - k1) / (k1 * kp * (kp + kc)));
}

}  // namespace stress
