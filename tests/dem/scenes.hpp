#pragma once
// Two-sphere scenes shared by the real-binary tests: one ReplaySetup and the matching export
// input (two equal spheres R = 1 mm, ρ = 2500 kg/m³ unless a scene says otherwise).
#include <cmath>
#include <string>

#include "dem/damping.hpp"
#include "dem/exports.hpp"
#include "dem/replay.hpp"

struct Scene {
  std::string name;
  luding::dem::ReplaySetup setup;
  luding::dem::ExportInput in;
};

// k1 [N/m], kp/k1, kc/k1, φf, f0 [N], e, v0 [m/s], dt [s], start gap [m].
inline Scene make_scene(const std::string& name, luding::dem::Code code, double k1, double kp_k1, double kc_k1,
                        double phi, double f0, double e, double v0, double dt, double gap, bool limit = false,
                        bool wall = false) {
  using namespace luding::dem;
  Scene s;
  s.name = name;
  const double r = 0.001, rho = 2500.0;
  const double m = 4.0 * M_PI / 3.0 * r * r * r * rho;  // LIGGGHTS / Yade sphere mass
  ReplaySetup& p = s.setup;
  luding::dem::ExportInput& x = s.in;
  p.m1 = m;
  p.m2 = wall ? 0.0 : m;
  p.r1 = p.r2 = r;
  p.v0 = v0;
  p.dt = dt;
  p.start_gap = gap;
  p.x1 = -r - 0.5 * gap;
  const double m_eff = wall ? m : m * m / (m + m), r_eff = wall ? r : r * r / (r + r);
  x.wall = wall;
  x.target = code_names()[static_cast<std::size_t>(code)];
  x.k1 = k1;
  x.kp = kp_k1 * k1;
  x.kc = kc_k1 * k1;
  x.phi_f = phi;
  x.f0 = f0;
  x.restitution = e;
  x.mu = 0.5;
  x.density = rho;
  x.radius = r;
  x.m_eff = m_eff;
  x.r_eff = r_eff;
  x.dt = dt;
  x.conv.limit_force = limit;
  p.law.code = code;
  p.law.k1 = code == Code::liggghts_hysteresis
                 ? hysteresis_k1(hysteresis_young(k1, r_eff, m_eff, 1.0, 0.45) / (2.0 * (1.0 - 0.45 * 0.45)), r_eff,
                                 m_eff, 1.0)
                 : k1;
  p.law.kp = kp_k1 * p.law.k1;
  p.law.kc = kc_k1 * p.law.k1;
  p.law.phi_f = phi;
  p.law.a12 = !wall ? 2.0 * r_eff : code == Code::yade ? 0.0 : code == Code::woo ? r : 2.0 * r;
  p.law.touch_is_contact = wall && (code == Code::liggghts_luding || code == Code::liggghts_hysteresis);
  p.law.f0 = f0;
  p.law.conv.limit_force = limit;
  p.law.gamma_n = liggghts_gamma(e, m_eff, p.law.k1);
  x.gamma_n = p.law.gamma_n;
  return s;
}
