#pragma once
// The step of an oblique replay of a velocity-Verlet code (LIGGGHTS, Aspherix, MercuryDPM):
// two spheres, or a sphere and the plane x = x_w, in the (x, z) plane with spins about y, moved
// as `fix nve/sphere` moves them (fix_nve_sphere.cpp:138-240: v += F dt/2m, x += v dt,
// ω += T dt/(2 I), I = 0.4 m R²; forces; v, ω the second half kick; MercuryDPM's
// BaseParticle.cc:718-776 is the same scheme), the normal force the code's routine of the
// head-on replay (runner.hpp), the tangential force its tangential model.
#include <cmath>

#include "oblique.hpp"
#include "runner.hpp"
#include "tangential_mercury.hpp"

namespace luding::dem {

struct Body2 {
  model::Vec2 x, v, f;
  double w = 0.0, torque = 0.0;
  double m = 0.0, r = 0.0;
};

template <Code C>
class ObliqueRunner {
 public:
  // First-contact normal n0 = +x from body i to body j; v_i − v_j = v0 n0 + v_t ẑ at t = 0, each
  // body with its momentum share; the free flight touches after start_gap/v0 exactly.
  explicit ObliqueRunner(const ObliqueSetup& o) : law_(o.s.law), tan_(o.tan), wall_(o.s.m2 == 0.0), dt_(o.s.dt) {
    const ReplaySetup& s = o.s;
    const double share = wall_ ? 1.0 : s.m2 / (s.m1 + s.m2), t_touch = s.start_gap / s.v0;
    const model::Vec2 g{s.v0, o.v_t};
    i_.m = s.m1, i_.r = s.r1, i_.v = share * g;
    j_.m = s.m2, j_.r = wall_ ? 0.0 : s.r2, j_.v = -(1.0 - share) * g;
    i_.x = {s.x1, 0.0};
    // x_j − x_i = (R_i + R_j) n0 + t_touch g at t = 0 (the wall: its plane at x_i + R_i + gap).
    const model::Vec2 rel = model::Vec2{s.r1 + j_.r, 0.0} + t_touch * (wall_ ? model::Vec2{s.v0, 0.0} : g);
    j_.x = i_.x + rel;
    evaluate();  // t = 0: forces once before the loop (as the head-on VV codes)
  }
  void step() {
    kick(i_), drift(i_);
    if (!wall_) kick(j_), drift(j_);
    evaluate();
    kick(i_);
    if (!wall_) kick(j_);
  }
  const Body2& i() const { return i_; }
  const Body2& j() const { return j_; }
  bool wall() const { return wall_; }
  bool active() const { return st_.active; }
  double overlap() const { return delta_; }
  double rate() const { return rate_; }     // δ' = −v_n (> 0 approaching)
  double force() const { return fn_; }      // normal force of the last call
  double f_hys() const { return fh_; }
  bool slip() const { return slip_; }
  model::Vec2 normal() const { return n_; }  // from i to j, of the last call
  const State& state() const { return st_; }
  const State& peak() const { return peak_; }

 private:
  // fix_nve_sphere.cpp:167-185: dtfm = dtf/m, v += dtfm f; dtirotate = dtf/INERTIA/(r² m).
  void kick(Body2& b) {
    const double dtf = 0.5 * dt_, dtfm = dtf / b.m;
    b.v.x += dtfm * b.f.x;
    b.v.z += dtfm * b.f.z;
    b.w += dtf / 0.4 / (b.r * b.r * b.m) * b.torque;
  }
  void drift(Body2& b) {
    b.x.x += dt_ * b.v.x;
    b.x.z += dt_ * b.v.z;
  }
  void evaluate();
  void contact(const Force& nf, model::Vec2 en, model::Vec2 d, model::Vec2 vr, double vn, double deltan, double r);
  double rolling(double wroll, double deltan, double fn);
  double rolling_spring(double wroll, double kr, double rmax, double damp, double reff);
  Params law_;
  TangentialLaw tan_;
  bool wall_;
  double dt_;
  Body2 i_, j_;
  State st_, peak_;
  model::Vec2 shear_, n_{1.0, 0.0};
  double roll_ = 0.0;  // epsd2's stored rolling torque (r_torque_old, about y)
  double delta_ = -INFINITY, rate_ = 0.0, fn_ = 0.0, fh_ = 0.0, last_ = -INFINITY;
  bool slip_ = false;
};

// One force call (pair_gran_base.h:351-392 geometry, surface_model_default.h:150-200 velocities,
// the normal routine, then the tangential model).
template <Code C>
void ObliqueRunner<C>::evaluate() {
  using model::Vec2;
  // delta = x_i − x_j (LIGGGHTS); against the wall the vector from the plane to the centre.
  const Vec2 d = wall_ ? Vec2{i_.x.x - j_.x.x, 0.0} : i_.x - j_.x;
  const double r = wall_ ? -d.x : std::sqrt(d.x * d.x + d.z * d.z);
  const double rinv = 1.0 / r;
  const Vec2 en{d.x * rinv, d.z * rinv};  // j → i
  const double deltan = i_.r + j_.r - r;
  const Vec2 vr = i_.v - j_.v;
  const double vn = vr.x * en.x + vr.z * en.z;
  i_.f = j_.f = {0.0, 0.0};
  i_.torque = j_.torque = 0.0;
  const Force nf = routine<C>(law_, st_, deltan, -vn);
  st_ = nf.next;
  delta_ = deltan, rate_ = -vn, fn_ = nf.force, fh_ = nf.f_hys, n_ = -1.0 * en, slip_ = false;
  if (st_.active && deltan > last_) peak_ = st_;
  last_ = deltan;
  if (!st_.active) {  // out of contact: the spring is gone (surfacesClose, cdf > 1 as exported)
    shear_ = {0.0, 0.0};
    roll_ = 0.0;
    if (nf.force != 0.0) i_.f = nf.force * en, j_.f = -1.0 * i_.f;  // Aspherix' non-contact ramp
    return;
  }
  contact(nf, en, d, vr, vn, deltan, r);
}

// The tangential model on the contact (after the normal routine), its torques, and the rolling
// model's (tangential_model_history.h:237-251: torque = −cr (en × F_t), its y component).
template <Code C>
void ObliqueRunner<C>::contact(const Force& nf, model::Vec2 en, model::Vec2 d, model::Vec2 vr, double vn,
                               double deltan, double r) {
  using model::Vec2;
  const double rinv = 1.0 / r;  // the same division as evaluate's
  const double cri = i_.r - 0.5 * deltan, crj = wall_ ? 0.0 : j_.r - 0.5 * deltan;
  const Vec2 vt{vr.x - vn * en.x, vr.z - vn * en.z};
  const double wr = (cri * i_.w + crj * j_.w) * rinv;  // (cri ω_i + crj ω_j)/r about y
  const Vec2 vtr{vt.x - d.z * wr, vt.z + d.x * wr};     // vt − delta × wr
  detail::TangentialForce tf;
  const double adhesion = law_.kc * deltan - law_.f0;  // kc δ − f0 (tan_luding, Aspherix)
  if constexpr (C == Code::mercurydpm)
    tf = detail::mercury_tangential(tan_, shear_, vtr, n_, j_.v - i_.v, r, wall_, dt_, std::fabs(nf.force));
  else if constexpr (C == Code::aspherix)
    tf = detail::aspherix_tangential(tan_, shear_, vtr, en, dt_, nf.force, adhesion);
  else
    tf = detail::liggghts_tangential(tan_, shear_, vtr, en, dt_, nf.force, adhesion);
  shear_ = tf.shear, slip_ = tf.slip;
  i_.f = {nf.force * en.x + tf.force.x, nf.force * en.z + tf.force.z};
  j_.f = -1.0 * i_.f;
  const double tor = en.z * tf.force.x - en.x * tf.force.z;
  i_.torque = -cri * tor;
  j_.torque = -crj * tor;
  if (tan_.rolling == RollingModel::none) return;
  const double rt = rolling(wall_ ? wr : i_.w - j_.w, deltan, nf.force);
  i_.torque -= rt;
  j_.torque += rt;
}

// rolling_model_epsd2.h:140-225 / rolling_model_cdt.h:95-160 about y: `wroll` is the code's
// relative spin (sidata.wr = cr ω_i/r against the wall, ω_i − ω_j for a pair); R* = R_i (wall),
// R_i R_j/(R_i + R_j). Returns the torque taken off body i and given to body j.
template <Code C>
double ObliqueRunner<C>::rolling(double wroll, double deltan, double fn) {
  const double reff = wall_ ? i_.r : i_.r * j_.r / (i_.r + j_.r);
  if (tan_.rolling == RollingModel::luding)  // rolling_model_luding.h:312,325,343
    return rolling_spring(wroll, law_.k1 * tan_.roll_stiffness * reff * reff,
                          tan_.mu_r * std::fabs(fn + law_.kc * deltan - law_.f0) * reff,
                          tan_.gamma_roll * tan_.roll_visc, reff);
  if (tan_.rolling == RollingModel::epsd)  // rolling_model_epsd.h:282,292,324 (sidata.kn = k1)
    return rolling_spring(wroll, 2.25 * law_.k1 * tan_.mu_r * tan_.mu_r * reff * reff,
                          std::fabs(fn) * reff * tan_.mu_r, tan_.roll_visc, reff);
  if (tan_.rolling == RollingModel::epsd2) {
    double rt = roll_ + wroll * (dt_ * (law_.k1 * reff * reff));  // kr = kt R*², kt = kn = k1
    const double rmax = std::fabs(fn) * reff * tan_.mu_r;
    if (std::fabs(rt) > rmax) rt *= rmax / std::fabs(rt);
    return roll_ = rt;
  }
  if (wroll == 0.0) return 0.0;  // cdt: μ_r k1 δ R* along the relative spin
  return wall_ ? tan_.mu_r * (deltan * law_.k1) * wroll / std::fabs(wroll) * reff
               : wroll * (tan_.mu_r * law_.k1 * deltan * reff / std::fabs(wroll));
}

// The spring-dashpot rolling torque of rolling_model_luding.h:286-348 and rolling_model_epsd.h:
// 247-331 (calcRollTorque) about y. The planar spin is normal to en, so wr_t = wr exactly (and
// epsd's torsionTorque on/off and luding's torsion part ω·en are the same/zero). The stored
// torque gains kr ω dt and is limited by rmax; below the limit the dashpot damp·2 sqrt(I_r kr) ω
// is added, not stored. luding: kr = sidata.kt k_R R*², sidata.kt = k1 (normal_model_luding.h:
// 123,196), rmax = μ_r |F_n + kc δ − f0| R* (kc, f0 the normal model's history slots :197-198),
// damp = γt c_R; epsd: kr = 2.25 kn μ_r² R*², rmax = |F_n| R* μ_r, damp = c_R. I_r (3D,
// luding :145, :218-221): 1.4 m_i R*² against the wall, 1.4 (m_i R_i²)(m_j R_j²)/(Σ) for a pair.
template <Code C>
double ObliqueRunner<C>::rolling_spring(double wroll, double kr, double rmax, double damp, double reff) {
  double rt = roll_ + wroll * (dt_ * kr);
  if (std::fabs(rt) > rmax) {  // full mobilisation: no dashpot
    rt *= rmax / std::fabs(rt);
    return roll_ = rt;
  }
  roll_ = rt;
  const double ii = i_.m * i_.r * i_.r, ij = wall_ ? 0.0 : j_.m * j_.r * j_.r;
  const double inertia = wall_ ? 1.4 * i_.m * reff * reff : 1.4 * ii * ij / (ii + ij);
  const double coef = damp * 2 * std::sqrt(inertia * kr);
  return rt + coef * wroll;
}

}  // namespace luding::dem
