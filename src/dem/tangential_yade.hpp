#pragma once
// Yade 2023.02a's oblique contact in the plane: Ig2_Sphere_Sphere_ScGeom / Ig2_Wall_Sphere_ScGeom
// (geometry, ScGeom::precompute), then Law2_ScGeom_LudingPhys_Basic (pkg/dem/LudingPM.cpp:113-201),
// one InteractionLoop pass at the bodies' x_n and v_{n−½} (docs/dialects.md "Oblique replays").
#include "oblique_leapfrog.hpp"
#include "routines.hpp"

namespace luding::dem {

class YadeContact : public LeapfrogContact<YadeContact> {
  friend class LeapfrogContact<YadeContact>;

 public:
  YadeContact(const LeapfrogSetup& o, bool wall)
      : law_(o.s.law), wall_(wall), r1_(o.s.r1), r2_(o.s.r2), ks_dt_(o.k_t * o.s.dt), tan2_(std::pow(o.tan_phi, 2)) {}

  // One pass: the load on the bodies (zero without an interaction).
  PairLoad evaluate(const Planar& p) {
    const Geometry g = geometry(p, r1_, r2_, wall_);
    delta_ = g.delta;
    if (!st_.active && g.delta < 0.0) return {};  // Ig2: no new interaction while apart
    if (st_.active && g.delta < 0.0) {            // Law2 returns false: the interaction is erased
      erase();
      return {};
    }
    if (!st_.active) {
      shear_ = {};  // isFresh: shearForce = 0; precompute(isNew): no rotation
      first_ = g.n;
    } else {
      rotate(g.n);
    }
    n_ = g.n;
    // ScGeom contactPoint: x1 + (r1 − δ/2) n (Ig2_Sphere_Sphere_ScGeom); for a wall the sphere's
    // centre projected onto the wall (Ig2_Wall_Sphere_ScGeom), i.e. x1 + (r1 − δ) n.
    const Vec2 c1 = (wall_ ? g.dist : r1_ - 0.5 * g.delta) * g.n;
    const Vec2 c2 = c1 + p.x1 - p.x2;
    return law(p, g, c1, c2);
  }

 private:
  // ScGeom::rotate (ScGeom.cpp:14-21): shearForce −= shearForce × (n_old × n_new); the twist
  // axis dt/2 n·(ω1 + ω2) n is zero for spins about y. The result is not projected back onto
  // the tangent plane (Yade's NOTE there): its normal part is carried, limited and applied.
  void rotate(Vec2 n) {
    const double a = cross_y(n_, n);  // orthonormal_axis = (0, a, 0)
    const Vec2 s = shear_;
    shear_ = {s.x + a * s.z, s.z - a * s.x};  // s × (0, a, 0) = (−a s_z, 0, a s_x)
  }
  // LudingPM.cpp:113-201 after the geometry.
  PairLoad law(const Planar& p, const Geometry& g, Vec2 c1, Vec2 c2) {
    const Vec2 rel = (p.v1 + model::spin_cross(p.w1, c1)) - (p.v2 + model::spin_cross(p.w2, c2));
    const double vn = dot(g.n, rel);
    const Vec2 vs = rel - vn * g.n;
    shear_ = shear_ + ks_dt_ * vs;  // shearForce += ks dt v_s
    const Force r = detail::yade(law_, st_, g.delta, vn);  // F_n = f_hys + G0 n·(v1 − v2)
    keep(r);
    const Vec2 fnv = r.force * g.n;
    const double max_fs = dot(fnv, fnv) * tan2_;  // |F_n|² tan²φ: damping and cohesion included
    Vec2 visc;
    if (dot(shear_, shear_) > max_fs) {
      shear_ = (std::sqrt(max_fs) / std::sqrt(dot(shear_, shear_))) * shear_;  // sliding: no viscous shear
    } else {
      visc = law_.gamma_n * vs;  // G0 v_s while sticking, not stored
    }
    const Vec2 f = fnv + shear_ + visc;
    // addForce(id1, −f), addForce(id2, f), addTorque(id1, −c1 × f), addTorque(id2, c2 × f)
    return {-1.0 * f, -cross_y(c1, f), cross_y(c2, f), r.force, r.f_hys, g.n};
  }
  Params law_;
  bool wall_;
  double r1_, r2_, ks_dt_, tan2_;
  State st_;
  Vec2 shear_, n_, first_;
  double delta_ = -INFINITY, fn_ = 0.0;
  model::Branch branch_ = model::Branch::separated;
};

}  // namespace luding::dem
