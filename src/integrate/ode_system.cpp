#include "ode_system.hpp"

#include <gsl/gsl_errno.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "state.hpp"

namespace luding::integrate::detail {

int OdeContext::dim() const { return oblique ? kObliqueDim : kHeadOnDim; }

void OdeContext::rhs(const double* y, double* f) const {
  const double x = y[X], v = y[V];
  const double force = bf.force(x, v), fh = bf.hysteretic(x);
  f[X] = v;
  f[V] = -force;
  f[WP] = fh * v;
  f[WV] = (force - fh - bf.conservative(x)) * v;
  if (!oblique) return;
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
  const double force = bf.force(x, v), fh = bf.hysteretic(x), cons = bf.conservative(x);
  const double dh = hysteretic_slope(bf, x), dcons = bf.contact ? 0.0 : bf.k;
  const double dd = bf.damping_slope(v);
  J[X * n + V] = 1.0;
  J[V * n + X] = -bf.k;
  J[V * n + V] = -dd;
  J[WP * n + X] = dh * v;
  J[WP * n + V] = fh;
  J[WV * n + X] = (bf.k - dh - dcons) * v;
  J[WV * n + V] = (force - fh - cons) + v * dd;
  if (oblique) tangential_jacobian(*this, y, J, n);
}

namespace {
bool all_finite(const double* a, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}

int rhs_callback(double, const double y[], double dydt[], void* params) {
  auto* c = static_cast<OdeContext*>(params);
  try {
    ++c->rhs_calls;
    // A trial state that overflowed (an implicit stepper's Newton iterate, a too long step on
    // the unstable adhesive branch): GSL_FAILURE makes the evolve retry with a shorter step.
    if (!all_finite(y, c->dim())) return GSL_FAILURE;
    c->rhs(y, dydt);
    if (!all_finite(dydt, c->dim()))
      throw std::runtime_error("non-finite derivative on branch " +
                               std::string(model::branch_name(c->bf.branch)));
    return GSL_SUCCESS;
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
