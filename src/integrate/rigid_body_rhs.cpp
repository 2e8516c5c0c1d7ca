// Equations of motion of the rigid_body engine (docs/oblique.md §2), scaled (m* = 1, k1 = 1).
// Two spheres, relative position p = r_i − r_j = −d n, n = (cos φ, sin φ) from i to j,
// t_φ = dn/dφ, g = v_i − v_j = δ' n − (ℓ/d) t_φ with ℓ = d² φ':
//   δ'' = −F_n − ℓ²/d³            (normal: contact force and the centrifugal term)
//   ℓ'  = −d f_t                  (orbit: the tangential force f_t on i along t_φ)
//   I_i ω_i' = −R_i f_t, I_j ω_j' = −R_j f_t  (torques at the contact point, lever R as DEM codes)
//   ξ'  = u_s while sticking      (the spring turns with t_φ: LIGGGHTS' rotation, in the plane)
// A wall: n fixed, w = g·t_φ with w' = f_t/m_i (m_i = m* = 1), I_i ω_i' = −R_i f_t.
#include <cmath>

#include "rigid_body.hpp"

namespace luding::integrate::detail::rigid {

namespace {
int sign_of(double a) { return a > 0.0 ? 1 : (a < 0.0 ? -1 : 0); }
constexpr double kConeTol = 1e-12;  // relative width of "on the cone" at a mode decision
double distance(const Model& m, const double* y) { return m.S - y[DEL]; }
double coulomb_limit(const Model& m, const double* y) {
  if (std::isinf(m.mu)) return INFINITY;
  return m.mu * std::fabs(coulomb_base(m, y));
}
}  // namespace

double normal_force(const Model& m, const double* y) { return m.k * y[DEL] + m.c + m.g * y[VEL]; }

double coulomb_base(const Model& m, const double* y) {
  return (m.k + m.kc) * y[DEL] + (m.c - m.f0) + m.g * y[VEL];
}

double tangential_speed(const Model& m, const double* y) {
  return m.wall ? y[ELL] : -y[ELL] / distance(m, y);
}

double slip_velocity(const Model& m, const double* y) {
  return tangential_speed(m, y) - (m.Ri * y[WI] + (m.wall ? 0.0 : m.Rj * y[WJ]));
}

double tangential_force(const Model& m, const double* y) {
  switch (m.mode) {
    case Mode::off: return 0.0;
    case Mode::stick: return -m.kt * y[XI] - m.gt * slip_velocity(m, y);
    case Mode::slip: return m.s * coulomb_limit(m, y);
  }
  return 0.0;
}

void rhs(const Model& m, const double* y, double* f) {
  const double fn = normal_force(m, y), ft = tangential_force(m, y), us = slip_velocity(m, y);
  f[DEL] = y[VEL];
  if (m.wall) {
    f[VEL] = -fn;
    f[PHI] = y[ELL];
    f[ELL] = ft;
    f[WJ] = 0.0;
  } else {
    const double d = distance(m, y);
    f[VEL] = -fn - y[ELL] * y[ELL] / (d * d * d);
    f[PHI] = y[ELL] / (d * d);
    f[ELL] = -d * ft;
    f[WJ] = -m.Rj * ft / m.Ij;
  }
  f[WI] = -m.Ri * ft / m.Ii;
  f[XI] = m.mode == Mode::stick ? us : 0.0;
  f[WC] = (m.k * y[DEL] + m.c) * y[VEL];  // hysteretic + conservative normal work
  f[WV] = m.g * y[VEL] * y[VEL];          // viscous normal work
  f[WF] = -ft * us;                       // tangential work (spring, damping, slip)
}

namespace {
// du_s/dτ and dA/dτ along the motion in the current mode.
void rates(const Model& m, const double* y, double& dus, double& da) {
  double f[kDim];
  rhs(m, y, f);
  if (m.wall) {
    dus = f[ELL] - m.Ri * f[WI];
  } else {
    const double d = distance(m, y);
    dus = -f[ELL] / d - y[ELL] * y[VEL] / (d * d) - (m.Ri * f[WI] + m.Rj * f[WJ]);
  }
  da = (m.k + m.kc) * y[VEL] + m.g * f[VEL];
}
// Slip in direction s persists while the stick force would keep leaving the cone:
// S = s (−k_t u_s − γ_t u_s') − dF_C/dτ > 0 (u_s' is the same in both modes on the cone).
double persistence(Model m, int s, const double* y) {
  m.mode = Mode::slip;
  m.s = s;
  double dus = 0.0, da = 0.0;
  rates(m, y, dus, da);
  const double a = coulomb_base(m, y);
  const double dfc = m.mu * (a != 0.0 ? sign_of(a) * da : std::fabs(da));
  return s * (-m.kt * slip_velocity(m, y) - m.gt * dus) - dfc;
}
double slaved_spring(const Model& m, int s, const double* y) {
  if (m.kt == 0.0) return 0.0;
  return -(s * coulomb_limit(m, y) + m.gt * slip_velocity(m, y)) / m.kt;
}
}  // namespace

double tswitch_value(const Model& m, TSwitch k, const double* y) {
  switch (k) {
    case TSwitch::stick_plus:
    case TSwitch::stick_minus: {
      const double ft = -m.kt * y[XI] - m.gt * slip_velocity(m, y);
      return (k == TSwitch::stick_plus ? ft : -ft) - coulomb_limit(m, y);
    }
    case TSwitch::slip_end: return persistence(m, m.s, y);
    case TSwitch::coulomb_zero: return coulomb_base(m, y);
  }
  return 0.0;
}

void decide_mode(Model& m, double* y, int forbid) {
  if (!m.contact) {
    m.mode = Mode::off;
    return;
  }
  if (m.mode == Mode::off) y[XI] = 0.0;  // a new contact starts with a relaxed spring
  if (std::isinf(m.mu)) {
    m.mode = Mode::stick;
    return;
  }
  if (m.mode == Mode::slip) {
    if (persistence(m, m.s, y) > 0.0) return;
    y[XI] = slaved_spring(m, m.s, y);
  }
  const double ft = -m.kt * y[XI] - m.gt * slip_velocity(m, y);
  const double fc = coulomb_limit(m, y);
  const double tol = kConeTol * (std::fabs(ft) + fc);
  m.mode = Mode::stick;
  if (std::fabs(ft) < fc - tol) return;
  // On or outside the cone: project onto it; slide if the stick force keeps leaving it (a
  // vanishing cone can be left on either side), else stick there (as docs/integrator.md §5).
  int s = ft != 0.0 ? sign_of(ft) : -sign_of(slip_velocity(m, y));
  if (s == 0) s = 1;
  for (const int side : {s, -s}) {
    if (side == -s && !(fc <= tol)) break;
    if (side != forbid && persistence(m, side, y) > 0.0) {
      m.mode = Mode::slip;
      m.s = side;
      return;
    }
  }
  if (std::fabs(ft) > fc + tol) y[XI] = slaved_spring(m, s, y);
}

}  // namespace luding::integrate::detail::rigid
