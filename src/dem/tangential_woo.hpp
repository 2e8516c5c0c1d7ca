#pragma once
// Woo's oblique contact in the plane: Cg2_Sphere_Sphere_L6Geom / Cg2_Wall_Sphere_L6Geom with
// Cg2_Any_Any_L6Geom__Base::handleSpheresLikeContact (src/dem/L6Geom.cpp:49-190: the local frame
// trsf carried step to step, relative velocities at mid-step in the mid-step frame), then
// Law2_L6Geom_LudingPhys::go (src/dem/Luding.cpp:141-232) with its sliding routine
// (Luding.cpp:86-136) for the tangential force and the rolling torque. One ContactLoop pass at
// x_{n+1}, v_{n+½} (after Leapfrog). Woo's defaults: approxMask 0, noRatch false, trsfRenorm 100.
#include "oblique_leapfrog.hpp"
#include "routines.hpp"

namespace luding::dem {

namespace detail {
// Luding_genericSlidingRoutine (Luding.cpp:86-136) for one component: trial −k ξ − η v; within
// the limit ξ += v dt (after the trial: one step's lag), else the force ft/|ft| · limit ·
// dynDivStat and ξ = −(F + η v)/k (0 for k = 0). The limit is squared: a negative one (adhesion)
// slides with the force flipped.
inline double woo_slide(double limit, double k, double visc, double v, double& xi, double dyn, double dt) {
  const double ft = -k * xi - visc * v;
  if (ft * ft <= limit * limit) {
    xi += v * dt;
    return ft;
  }
  const double f = (ft / std::fabs(ft)) * (limit * dyn);
  xi = k > 0.0 ? (-1.0 / k) * (f + visc * v) : 0.0;
  return f;
}
}  // namespace detail

class WooContact : public LeapfrogContact<WooContact> {
  friend class LeapfrogContact<WooContact>;

 public:
  static constexpr long kTrsfRenorm = 100;  // L6Geom.hpp:37
  WooContact(const LeapfrogSetup& o, bool wall)
      : o_(o), law_(o.s.law), wall_(wall), r1_(o.s.r1), r2_(o.s.r2), dt_(o.s.dt) {}

  // One pass after step number `step` (Scene.step, for the renormalisation).
  PairLoad evaluate(const Planar& p, long step) {
    const Geometry g = geometry(p, r1_, r2_, wall_);
    delta_ = g.delta;
    // Cg2_Sphere_Sphere_L6Geom: contPt = x1 + (r1 + uN/2) n; the wall: the sphere's centre
    // projected onto it.
    const Vec2 cp = wall_ ? Vec2{p.x2.x, p.x1.z} : p.x1 + (r1_ - 0.5 * g.delta) * g.n;
    if (!st_.active) {
      if (g.delta < 0.0) return {};  // not touching: no contact is created
      create(g.n, cp);
      return law(p, g, 0.0, 0.0, 0.0, cp);  // the new geometry's vel and angVel are zero
    }
    if (g.delta < 0.0) {  // uN > 0: Law2 returns false, the contact dissolves
      erase();
      return {};
    }
    return update(p, g, cp, step);
  }
  Vec2 tangent() const { return t_; }              // the in-plane tangent column of trsf
  bool in_plane_y() const { return in_plane_y_; }  // it is col 1 (else col 2)

 private:
  // L6Geom::setInitialLocalCoords: locY = n × (|n_y| < |n_z| ? ŷ : ẑ), normalised. In the plane
  // this is in-plane (n_z ≠ 0) or ∓ŷ (n_z = 0); the other tangent axis is n × locY.
  void create(Vec2 n, Vec2 cp) {
    st_ = {};
    xi_ = xi_r_ = 0.0;
    first_ = n_ = n;
    cp_ = cp;
    in_plane_y_ = std::fabs(n.z) > 0.0;
    if (in_plane_y_) {
      const Vec2 y{-n.z, n.x};  // n × ŷ
      const Vec2 y1 = y - dot(y, n) * n;
      const double len = std::sqrt(dot(y1, y1));
      t_ = {y1.x / len, y1.z / len};  // Eigen normalize(): v / |v|
      e_ = cross_y(n, t_);
    } else {
      e_ = -n.x / std::fabs(n.x);  // n × ẑ = (0, −n_x, 0), normalised
      t_ = {-e_ * n.z, e_ * n.x};  // n × (0, e, 0)
    }
  }
  PairLoad update(const Planar& p, const Geometry& g, Vec2 cp, long step);
  PairLoad law(const Planar& p, const Geometry& g, double vel_n, double vel_t, double ang_r, Vec2 cp);

  LeapfrogSetup o_;
  Params law_;
  bool wall_;
  double r1_, r2_, dt_;
  State st_;
  Vec2 n_, first_, cp_, t_;  // trsf col 0, the in-plane tangent column, node->pos
  double e_ = 0.0;           // y of the out-of-plane column
  bool in_plane_y_ = false;  // the in-plane tangent is trsf col 1 (else col 2)
  double xi_ = 0.0, xi_r_ = 0.0;
  double delta_ = -INFINITY, fn_ = 0.0;
  model::Branch branch_ = model::Branch::separated;
};

// handleSpheresLikeContact's update (L6Geom.cpp:75-190) in the plane. normRotVec = n⁻ × n = a ŷ;
// the twist vector is zero (spins about y are normal to n).
inline PairLoad WooContact::update(const Planar& p, const Geometry& g, Vec2 cp, long step) {
  const Vec2 prev = n_, n = g.n;
  const double a = cross_y(prev, n);
  Vec2 mid = 0.5 * (prev + n);
  const double mid_norm = std::sqrt(dot(mid, mid));
  mid = mid_norm == 0.0 ? n : Vec2{mid.x / mid_norm, mid.z / mid_norm};
  // midTrsf col 1 = c1 − c1 × (a ŷ)/2, currTrsf col 1 = c1 − mid col 1 × (a ŷ): a column along
  // ŷ is unchanged; an in-plane one t: t × (a ŷ) = (−a t_z, a t_x).
  Vec2 t_mid, t_cur = t_;
  double e_mid = e_, e_cur = e_;
  Vec2 n_cur = n;
  if (in_plane_y_) {
    t_mid = {t_.x + 0.5 * a * t_.z, t_.z - 0.5 * a * t_.x};
    t_cur = {t_.x + a * t_mid.z, t_.z - a * t_mid.x};
  }
  if (kTrsfRenorm > 0 && step % kTrsfRenorm == 0) {  // col 0 normalised, col 1 orthonormalised to it
    const double nn = std::sqrt(dot(n_cur, n_cur));
    n_cur = {n_cur.x / nn, n_cur.z / nn};
    if (in_plane_y_) {
      t_cur = t_cur - dot(t_cur, n_cur) * n_cur;
      const double tn = std::sqrt(dot(t_cur, t_cur));
      t_cur = {t_cur.x / tn, t_cur.z / tn};
    }
  }
  if (in_plane_y_) {  // col 2 = col 0 × col 1, out of the plane
    e_mid = cross_y(mid, t_mid);
    e_cur = cross_y(n_cur, t_cur);
  } else {  // col 2 = col 0 × (0, e, 0), in the plane
    t_mid = {-e_ * mid.z, e_ * mid.x};
    t_cur = {-e_ * n_cur.z, e_ * n_cur.x};
  }
  // Mid-step branches: midContPt − (x − dt/2 v); relVel = (v2 + ω2 × c2) − (v1 + ω1 × c1).
  const Vec2 cmid = 0.5 * (cp_ + cp);
  const Vec2 c1 = cmid - (p.x1 - (dt_ / 2.0) * p.v1), c2 = cmid - (p.x2 - (dt_ / 2.0) * p.v2);
  const Vec2 rel = (p.v2 + model::spin_cross(p.w2, c2)) - (p.v1 + model::spin_cross(p.w1, c1));
  n_ = n_cur;
  t_ = t_cur;
  e_ = e_cur;
  // g.vel = midTrsfᵀ relVel, g.angVel = midTrsfᵀ (ω2 − ω1)
  return law(p, g, dot(mid, rel), dot(t_mid, rel), e_mid * (p.w2 - p.w1), cp);
}

// Law2_L6Geom_LudingPhys::go: fn = f_hys − viscN vel_N; the tangential limit tanφ (fn + ka δ)
// and the rolling one statR (fn + ka δ) a12 (Luding.cpp:204-211); the local force (−fn, −ft)
// and torque −mr applied to body A by the current trsf at node->pos (Contact.cpp
// getForceTorqueBranch), −(…) to body B.
inline PairLoad WooContact::law(const Planar& p, const Geometry& g, double vel_n, double vel_t, double ang_r,
                                Vec2 cp) {
  const Force r = detail::woo(law_, st_, g.delta, -vel_n);
  keep(r);
  const double adh = r.force + law_.kc * g.delta;
  const double ft = detail::woo_slide(o_.tan_phi * adh, o_.k_t, o_.visc_t, vel_t, xi_, o_.dyn_div_stat, dt_);
  const double mr =
      detail::woo_slide(o_.stat_r * adh * law_.a12, o_.k_r, o_.visc_r, ang_r, xi_r_, o_.dyn_div_stat, dt_);
  cp_ = cp;
  const Vec2 f1 = (-r.force) * n_ + (-ft) * t_;
  const double tr = e_ * (-mr);
  return {f1, cross_y(cp - p.x1, f1) + tr, cross_y(cp - p.x2, -1.0 * f1) - tr, r.force, r.f_hys, n_};
}

}  // namespace luding::dem
