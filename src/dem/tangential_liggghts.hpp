#pragma once
// LIGGGHTS-PUBLIC 3.8.0 tangential models on the planar contact (docs/dialects.md "Oblique
// replays"), and Aspherix's documented total-force rule on the same spring. Pure: the spring in,
// the force and the next spring out. en: unit normal from body j to body i (LIGGGHTS'
// delta/r); vtr: tangential contact-point velocity of i relative to j.
#include <cmath>

#include "model/oblique.hpp"
#include "oblique.hpp"

namespace luding::dem::detail {

using model::Vec2;

struct TangentialForce {
  Vec2 force;  // on body i [N]
  Vec2 shear;  // the spring after the call [m]
  bool slip = false;
};

// shear += vtr dt, then the component along the current normal removed ("rotate shear
// displacements", tangential_model_history.h:153-161, tangential_model_luding_tn.h:111-119).
inline Vec2 liggghts_carry(Vec2 shear, Vec2 vtr, Vec2 en, double dt) {
  shear.x += vtr.x * dt;
  shear.z += vtr.z * dt;
  const double rsht = shear.x * en.x + shear.z * en.z;
  shear.x -= rsht * en.x;
  shear.z -= rsht * en.z;
  return shear;
}

// tangential_model_history.h:163-215 (limit = μ|F_n| on the elastic part, slip at μ, shear
// reset to −F/kt; damping only while sticking, uncapped) and tangential_model_luding_tn.h:120-150
// (limit = μ_s|F_n + kc δ − f0|, slip at μ_d). `adhesion` = kc δ − f0 (0 for history).
inline TangentialForce liggghts_tangential(const TangentialLaw& t, Vec2 shear, Vec2 vtr, Vec2 en, double dt,
                                           double fn, double adhesion) {
  TangentialForce out;
  out.shear = liggghts_carry(shear, vtr, en, dt);
  const double shrmag = std::sqrt(out.shear.x * out.shear.x + out.shear.z * out.shear.z);
  Vec2 ft{-(t.kt * out.shear.x), -(t.kt * out.shear.z)};
  const double ft_shear = t.kt * shrmag;
  const double normal = t.model == TangentialModel::tan_luding ? std::fabs(fn + adhesion) : std::fabs(fn);
  if (ft_shear > t.mu * normal) {
    out.slip = true;
    if (shrmag != 0.0) {
      const double ratio = t.mu_d * normal / ft_shear;
      ft.x *= ratio;
      ft.z *= ratio;
      out.shear = {-ft.x / t.kt, -ft.z / t.kt};
    } else {
      ft = {0.0, 0.0};
    }
  } else {
    ft.x -= t.gamma_t * vtr.x;
    ft.z -= t.gamma_t * vtr.z;
  }
  out.force = ft;
  return out;
}

// Aspherix (manual, docs/dialects.md §2: "Coulomb on the total tangential force with an
// adhesion-shifted normal force") [INFERRED form: LIGGGHTS' carried spring, the trial force
// −kt ξ − γt v on the cone μ|F_n + kc δ − f0|, ξ = −(F + γt v)/kt while sliding, as model.md (12)].
inline TangentialForce aspherix_tangential(const TangentialLaw& t, Vec2 shear, Vec2 vtr, Vec2 en, double dt,
                                           double fn, double adhesion) {
  TangentialForce out;
  out.shear = liggghts_carry(shear, vtr, en, dt);
  Vec2 ft{-t.kt * out.shear.x - t.gamma_t * vtr.x, -t.kt * out.shear.z - t.gamma_t * vtr.z};
  const double mag = std::hypot(ft.x, ft.z), limit = t.mu * std::fabs(fn + adhesion);
  if (mag > limit) {
    out.slip = true;
    const double s = mag > 0.0 ? limit / mag : 0.0;
    ft = {ft.x * s, ft.z * s};
    out.shear = {-(ft.x + t.gamma_t * vtr.x) / t.kt, -(ft.z + t.gamma_t * vtr.z) / t.kt};
  }
  out.force = ft;
  return out;
}

}  // namespace luding::dem::detail
