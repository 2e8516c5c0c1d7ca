#pragma once
// The ODE right-hand side fixed to the current branch (and tangential mode), its Jacobian, and
// the C callbacks GSL calls. No exception crosses a callback: it is stored and GSL_EBADFUNC
// returned; the loop rethrows it after the GSL call (docs/integrator.md).
#include <gsl/gsl_odeiv2.h>

#include <exception>

#include "scaled.hpp"
#include "state.hpp"
#include "tangential.hpp"

namespace luding::integrate::detail {

struct OdeContext {
  BranchForce bf;
  TangentialModel tm;
  TState ts;
  bool oblique = false;
  long rhs_calls = 0;
  std::exception_ptr error;  // set by a callback that failed

  // dy/dτ on the current branch: x' = v, v' = −F, W_v' = (F − f_hys − f_cons) v, and, oblique,
  // u' = (m*/m_t) F_t, ξ' = u (stick), W_f' = −F_t u.  (W_p = ∫ f_hys dδ is a closed form.)
  void rhs(const double* y, double* dydt) const {
    const double x = y[X], v = y[V];
    const double d = bf.damping(v);
    dydt[X] = v;
    dydt[V] = -(bf.k * x + bf.c + d);
    // F − f_hys − f_cons is the damping force exactly (f_hys = F − γ δ' − f0 in contact, f_cons =
    // the whole static force outside), except on the limitForce dent where F is clipped to 0
    // but f_hys is not. Written out, not as a difference: undamped it is exactly 0, where the
    // difference of three O(F) terms would leave rounding noise no step meets at abs_tol.
    dydt[WV] = (bf.hclip ? d - bf.hysteretic(x) : d) * v;
    if (oblique) tangential_rhs(y, dydt);
  }
  void jacobian(const double* y, double* dfdy) const;  // row-major, dim × dim
  int dim() const { return oblique ? kObliqueDim : kHeadOnDim; }

 private:
  void tangential_rhs(const double* y, double* dydt) const;
};

gsl_odeiv2_system make_system(OdeContext& ctx);

}  // namespace luding::integrate::detail
