#include "tangential.hpp"

#include <cmath>

#include "state.hpp"

namespace luding::integrate::detail {

namespace {
int sign_of(double a) { return a > 0.0 ? 1 : (a < 0.0 ? -1 : 0); }
// Relative width of "on the cone" when a mode is decided at an event (round-off of F_C, F_t).
constexpr double kConeTol = 1e-12;
}  // namespace

TangentialModel make_tangential(const model::Scene& s, const Scaling& sc) {
  TangentialModel tm;
  tm.kt = s.tangential.k_t / sc.k1;
  tm.gt = s.tangential.gamma_t / sc.gamma_unit();
  tm.r = sc.m / s.tangential.m_t;
  tm.mu = s.tangential.mu;
  return tm;
}

double coulomb_limit(const TangentialModel& tm, const BranchForce& bf, double x, double v) {
  if (std::isinf(tm.mu)) return INFINITY;
  return tm.mu * std::fabs(bf.coulomb_base(x, v));
}

double coulomb_rate(const TangentialModel& tm, const BranchForce& bf, double x, double v) {
  if (std::isinf(tm.mu)) return 0.0;
  const double a = bf.coulomb_base(x, v), ar = bf.coulomb_base_rate(x, v);
  return tm.mu * (a != 0.0 ? sign_of(a) * ar : std::fabs(ar));  // d|A|/dt, one-sided at A = 0
}

double tangential_force(const TangentialModel& tm, const TState& ts, const BranchForce& bf, double x, double v,
                        double u, double xi) {
  switch (ts.mode) {
    case TMode::off: return 0.0;
    case TMode::stick: return -tm.kt * xi - tm.gt * u;
    case TMode::slip: return ts.s * coulomb_limit(tm, bf, x, v);
  }
  return 0.0;
}

double slip_persistence(const TangentialModel& tm, const BranchForce& bf, int s, double x, double v, double u) {
  const double fc = coulomb_limit(tm, bf, x, v);
  return -s * tm.kt * u - tm.gt * tm.r * fc - coulomb_rate(tm, bf, x, v);
}

double slaved_spring(const TangentialModel& tm, const BranchForce& bf, int s, double x, double v, double u) {
  if (tm.kt == 0.0) return 0.0;
  return -(s * coulomb_limit(tm, bf, x, v) + tm.gt * u) / tm.kt;
}

TState decide_mode(const TangentialModel& tm, const BranchForce& bf, TState ts, double* y, int forbid) {
  const double x = y[X], v = y[V], u = y[U];
  if (!bf.contact) return {TMode::off, 0, 0};
  if (ts.mode == TMode::off) y[XI] = 0.0;  // a new contact starts with a relaxed spring
  if (std::isinf(tm.mu)) return {TMode::stick, 0, 0};
  if (ts.mode == TMode::slip) {
    if (slip_persistence(tm, bf, ts.s, x, v, u) > 0.0) return ts;
    y[XI] = slaved_spring(tm, bf, ts.s, x, v, u);
  }
  const double ft = -tm.kt * y[XI] - tm.gt * u;
  const double fc = coulomb_limit(tm, bf, x, v);
  const double tol = kConeTol * (std::fabs(ft) + fc);
  if (std::fabs(ft) < fc - tol) return {TMode::stick, 0, 0};
  // On or outside the cone: project onto it (LIGGGHTS: F_t ← F_C F_t/|F_t|); slide in the
  // direction of the force if the stick force would keep leaving the cone, else stick there.
  // A vanishing cone (F_C = 0) can also be left on its other side.
  int s = ft != 0.0 ? sign_of(ft) : sign_of(-tm.kt * u);
  if (s == 0) s = 1;
  for (const int side : {s, -s}) {
    if (side == -s && !(fc <= tol)) break;
    if (side != forbid && slip_persistence(tm, bf, side, x, v, u) > 0.0) return {TMode::slip, side, 0};
  }
  if (std::fabs(ft) > fc + tol) y[XI] = slaved_spring(tm, bf, s, x, v, u);
  return {TMode::stick, 0, 0};
}

double tangential_switch_value(const TangentialModel& tm, const BranchForce& bf, const TState& ts, TSwitch k,
                               const double* y) {
  const double x = y[X], v = y[V], u = y[U];
  switch (k) {
    case TSwitch::stick_plus:
    case TSwitch::stick_minus: {
      const double ft = -tm.kt * y[XI] - tm.gt * u;
      return (k == TSwitch::stick_plus ? ft : -ft) - coulomb_limit(tm, bf, x, v);
    }
    case TSwitch::slip_end: return slip_persistence(tm, bf, ts.s, x, v, u);
    case TSwitch::coulomb_zero: return bf.coulomb_base(x, v);
  }
  return 0.0;
}

int tangential_guards(const TangentialModel& tm, const BranchForce& bf, const TState& ts, const double* y,
                      TGuard* out) {
  if (ts.mode == TMode::off || std::isinf(tm.mu)) return 0;
  if (ts.mode == TMode::stick) {
    out[0] = {TSwitch::stick_plus, +1};
    out[1] = {TSwitch::stick_minus, +1};
    return 2;
  }
  out[0] = {TSwitch::slip_end, -1};
  const int side = ts.a_side != 0 ? ts.a_side : (bf.coulomb_base(y[X], y[V]) > 0.0 ? 1 : -1);
  out[1] = {TSwitch::coulomb_zero, -side};  // A leaves its side: d|A|/dt flips
  return 2;
}

}  // namespace luding::integrate::detail
