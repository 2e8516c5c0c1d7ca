#include "invariants.hpp"

#include <cmath>
#include <cstdio>

#include "checks.hpp"

namespace luding::fuzz {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

namespace {
bool finite_pos(double x) { return std::isfinite(x) && x > 0.0; }
bool finite_nonneg(double x) { return std::isfinite(x) && x >= 0.0; }

struct Checker {
  const char* target;
  void operator()(bool ok, const std::string& what) const {
    if (!ok) fail(target, what);
  }
};
}  // namespace

void check_law(const char* target, const model::LawParams& p, const std::string& nan_ok) {
  const Checker require{target};
  // A free parameter's placeholder: NaN is allowed, and invariants through it are skipped.
  auto skip = [&](const char* symbol, double x) { return std::isnan(x) && nan_ok.find(symbol) != std::string::npos; };
  const bool k1 = skip("k1", p.k1), kp = skip("kp", p.kp);
  if (!k1) require(finite_pos(p.k1), "k1 = " + num(p.k1) + " (must be finite > 0)");
  if (!kp) require(std::isfinite(p.kp), "kp = " + num(p.kp) + " (must be finite)");
  if (!k1 && !kp) require(p.kp > p.k1, "kp = " + num(p.kp) + " (must be > k1 = " + num(p.k1) + ")");
  if (!skip("kc", p.kc)) require(finite_nonneg(p.kc), "kc = " + num(p.kc) + " (must be finite >= 0)");
  const bool phi = skip("phi_f", p.phi_f);
  if (!phi) require(finite_pos(p.phi_f), "phi_f = " + num(p.phi_f) + " (must be finite > 0)");
  if (!skip("f0", p.f0)) require(std::isfinite(p.f0) && p.f0 <= 0.0, "f0 = " + num(p.f0) + " (must be finite <= 0)");
  require(finite_pos(p.a12), "a12 = 2 R* = " + num(p.a12) + " (must be finite > 0)");
  require(finite_nonneg(p.delta_c), "delta_c = " + num(p.delta_c) + " (must be finite >= 0)");
  require(finite_nonneg(p.gamma_n), "gamma_n = " + num(p.gamma_n) + " (must be finite >= 0)");
  if (!k1 && !kp && !phi)
    require(finite_pos(model::delta_star(p)),
            "delta_star = " + num(model::delta_star(p)) + " (eq. 2 must give a finite plastic limit > 0)");
  if (p.viscous.on) {
    require(finite_pos(p.viscous.fluid_viscosity), "FluidViscosity = " + num(p.viscous.fluid_viscosity));
    require(finite_pos(p.viscous.critical_stokes), "CriticalStokes = " + num(p.viscous.critical_stokes));
    require(finite_pos(p.viscous.max_restitution) && p.viscous.max_restitution <= 1.0,
            "MaximumRestitution = " + num(p.viscous.max_restitution));
  }
}

void check_case(const char* target, const io::Case& c, const io::Needs& n, const std::string& nan_ok) {
  const Checker require{target};
  check_law(target, c.law, nan_ok);
  require(finite_pos(c.pair.r_eff), "r_eff = " + num(c.pair.r_eff));
  if (n.mass) {
    require(finite_pos(c.pair.m_eff), "m_eff = " + num(c.pair.m_eff) + " with Needs.mass");
    require(finite_pos(c.scene.tangential.m_t), "tangential mass m_t = " + num(c.scene.tangential.m_t));
  }
  if (n.impact) {
    require(finite_pos(c.scene.approach_speed), "impact.velocity = " + num(c.scene.approach_speed));
    require(c.scene.angle_deg >= 0.0 && c.scene.angle_deg < 90.0, "impact.angle_deg = " + num(c.scene.angle_deg));
  }
  require(finite_nonneg(c.scene.tangential.mu), "coefficientFriction = " + num(c.scene.tangential.mu));
  for (double x : c.path) require(std::isfinite(x), "path entry " + num(x));
  if (n.path) require(!c.path.empty(), "empty path with Needs.path");
  for (double v : c.sweep_velocities) require(finite_pos(v), "sweep velocity " + num(v));
  if (n.sweep) require(!c.sweep_velocities.empty(), "empty sweep with Needs.sweep");
  require(c.solver.rel_tol >= 1e-16 && c.solver.rel_tol < 1.0, "solver.rel_tol = " + num(c.solver.rel_tol));
  require(c.solver.abs_tol >= 0.0 && c.solver.abs_tol < 1.0, "solver.abs_tol = " + num(c.solver.abs_tol));
  require(finite_nonneg(c.solver.dt), "solver.dt = " + num(c.solver.dt));
}

}  // namespace luding::fuzz
