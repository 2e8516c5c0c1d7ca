#pragma once
// MercuryDPM SlidingFrictionInteraction (kuwt/MercuryDPM_fork fb0ebf1d,
// Kernel/Interactions/FrictionForceInteractions/SlidingFrictionInteraction.cc:106-197) on the
// planar contact: the spring integrated with the rigid-rotation correction of its normal part,
// the trial force −k_t ξ − γ_t v_t limited on the TOTAL force by μ_s |F_n|, slip at μ.
#include <cmath>

#include "tangential_liggghts.hpp"

namespace luding::dem::detail {

// n: unit normal from i to j; vt: tangential contact velocity of i relative to j; dv = v_j − v_i
// of the centres; dist = |x_j − x_i| (ignored for a wall, `wall`).
inline TangentialForce mercury_tangential(const TangentialLaw& t, Vec2 spring, Vec2 vt, Vec2 n, Vec2 dv,
                                          double dist, bool wall, double dt, double fn_abs) {
  TangentialForce out;
  out.shear = spring;
  out.force = {0.0, 0.0};
  if (fn_abs == 0.0 || t.mu == 0.0) return out;  // :109, :114: no friction at all
  // computeSlidingSpring (:176-197): v_s = v_t − [ξ·(v_P − v_I)/|r_PI|] n (pair), v_t (wall).
  Vec2 vs = vt;
  if (!wall) vs = vt - (model::dot(spring, dv) / dist) * n;
  out.shear = spring + dt * vs;
  Vec2 ft = -t.kt * out.shear - t.gamma_t * vt;
  const double f2 = model::dot(ft, ft);
  if (f2 > (t.mu * fn_abs) * (t.mu * fn_abs)) {  // sticking iff |F_t|² ≤ (μ_s |F_n|)²
    out.slip = true;
    ft = (t.mu_d * fn_abs / std::sqrt(f2)) * ft;
    out.shear = (-1.0 / t.kt) * (ft + t.gamma_t * vt);
  }
  out.force = ft;
  return out;
}

}  // namespace luding::dem::detail
