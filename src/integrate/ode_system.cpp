#include "ode_system.hpp"

#include <gsl/gsl_errno.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "state.hpp"

namespace luding::integrate::detail {

void OdeContext::tangential_rhs(const double* y, double* f) const {
  const double x = y[X], v = y[V];
  const double u = y[U];
  const double ft = tangential_force(tm, ts, bf, x, v, u, y[XI]);
  f[U] = tm.r * ft;
  f[XI] = ts.mode == TMode::stick ? u : 0.0;
  f[WF] = -ft * u;
}

namespace {
// Slope of f_hys in x (0 where the limitForce dent clips it).
double hysteretic_slope(const BranchForce& bf, double x) {
  if (!bf.contact || (bf.hclip && bf.hk * x + bf.hc < 0.0)) return 0.0;
  return bf.hk;
}

void tangential_jacobian(const OdeContext& c, const double* y, double* J, int n) {
  const double x = y[X], v = y[V], u = y[U];
  const double ft = tangential_force(c.tm, c.ts, c.bf, x, v, u, y[XI]);
  auto at = [&](int i, int j) -> double& { return J[i * n + j]; };
  if (c.ts.mode == TMode::stick) {
    at(U, U) = -c.tm.r * c.tm.gt;
    at(U, XI) = -c.tm.r * c.tm.kt;
    at(XI, U) = 1.0;
    at(WF, U) = -ft + c.tm.gt * u;
    at(WF, XI) = c.tm.kt * u;
  } else if (c.ts.mode == TMode::slip) {
    const double a = c.bf.coulomb_base(x, v);
    const double sa = c.ts.s * c.tm.mu * (a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0));
    const double dfx = sa * (c.bf.k + c.bf.kc), dfv = sa * c.bf.damping_slope(v);
    at(U, X) = c.tm.r * dfx;
    at(U, V) = c.tm.r * dfv;
    at(WF, X) = -u * dfx;
    at(WF, V) = -u * dfv;
    at(WF, U) = -ft;
  }
}
}  // namespace

void OdeContext::jacobian(const double* y, double* J) const {
  const int n = dim();
  for (int i = 0; i < n * n; ++i) J[i] = 0.0;
  const double x = y[X], v = y[V];
  const double fh = bf.hysteretic(x), dh = hysteretic_slope(bf, x);
  const double dd = bf.damping_slope(v);
  J[X * n + V] = 1.0;
  J[V * n + X] = -bf.k;
  J[V * n + V] = -dd;
  J[WV * n + X] = bf.hclip ? -dh * v : 0.0;  // as rhs(): the damping force (minus f_hys clipped)
  J[WV * n + V] = (bf.damping(v) - (bf.hclip ? fh : 0.0)) + v * dd;
  if (oblique) tangential_jacobian(*this, y, J, n);
}

namespace {
// One branch per array instead of one per element (the callback runs ~13 times per step); the
// element tests are independent (no dependency chain), and N is known: unrolled.
template <int N>
bool all_finite(const double* a) {
  bool ok = true;
  for (int i = 0; i < N; ++i) ok &= std::isfinite(a[i]);
  return ok;
}

[[gnu::cold, gnu::noinline]] int non_finite_derivative(OdeContext* c) {
  c->error = std::make_exception_ptr(
      std::runtime_error("non-finite derivative on branch " + std::string(model::branch_name(c->bf.branch))));
  return GSL_EBADFUNC;
}

template <int N>
int rhs_of(const double* y, double* dydt, OdeContext* c) {
  // A trial state that overflowed (an implicit stepper's Newton iterate, a too long step on
  // the unstable adhesive branch): GSL_FAILURE makes the evolve retry with a shorter step.
  if (!all_finite<N>(y)) return GSL_FAILURE;
  c->rhs(y, dydt);
  return all_finite<N>(dydt) ? GSL_SUCCESS : non_finite_derivative(c);
}

int rhs_callback(double, const double y[], double dydt[], void* params) {
  auto* c = static_cast<OdeContext*>(params);
  ++c->rhs_calls;
  try {  // pure arithmetic today; anything thrown later must still not cross GSL
    return c->oblique ? rhs_of<kObliqueDim>(y, dydt, c) : rhs_of<kHeadOnDim>(y, dydt, c);
  } catch (...) {
    c->error = std::current_exception();
    return GSL_EBADFUNC;
  }
}

int jacobian_callback(double, const double y[], double* dfdy, double dfdt[], void* params) {
  auto* c = static_cast<OdeContext*>(params);
  try {
    c->jacobian(y, dfdy);
    for (int i = 0; i < c->dim(); ++i) dfdt[i] = 0.0;  // autonomous
    return GSL_SUCCESS;
  } catch (...) {
    c->error = std::current_exception();
    return GSL_EBADFUNC;
  }
}
}  // namespace

gsl_odeiv2_system make_system(OdeContext& ctx) {
  return gsl_odeiv2_system{rhs_callback, jacobian_callback, static_cast<size_t>(ctx.dim()), &ctx};
}

}  // namespace luding::integrate::detail
