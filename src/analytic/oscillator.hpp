#pragma once
// The motion on one branch of the law in scaled variables (docs/exact-solver.md):
//   x'' + 2η x' + w2 x = β,   t in units of T = √(m*/k1), x in units of D = v0 T,
// with w2 = k/k1, η = γ/(2√(m* k1)), β = −c/(k1 D) from model::branch_force (model.md §4, last
// item). w2 may be positive (loading, un/reloading), negative (adhesive branch, non-contact ramp)
// or zero (force-free dent, free drift); η ≥ 0 any (under-, over-, critically damped).
//
// Written as x(t) = x0 + v0 y1(t) + f I1(t), f = β − w2 x0, where y1 is the fundamental
// solution (y1(0) = 0, y1'(0) = 1) and I1 = ∫0^t y1: no equilibrium β/w2 appears, so nothing
// cancels as k → 0, and near critical damping y1 uses expm1 (sinh(rt)/r → t smoothly).
#include <cmath>

namespace luding::analytic {

struct Oscillator {
  double w2 = 0.0;    // k / k1
  double eta = 0.0;   // γ / (2 √(m* k1))
  double beta = 0.0;  // −c / (k1 D)
};

// The first zero after t = 0 of a homogeneous solution y (y'' + 2η y' + w2 y = 0).
struct Zero {
  double t = INFINITY;       // first zero with t > 0 (INFINITY: there is none)
  int direction = 0;         // sign of y just after the zero: +1 = y crosses upward
  double period = INFINITY;  // underdamped: later zeros every π/ωd, alternating direction
  // Underdamped: cos(ωd t), sin(ωd t) of this first zero t, exact from y(0), y'(0) (no sincos
  // needed to evaluate a motion there; stale once t is moved on by period); NaN otherwise.
  double cos_rt = NAN, sin_rt = NAN;
};

// y1, y1' and I1 at time t (the basis of every solution).
struct Basis {
  double y1 = 0.0, dy1 = 0.0, i1 = 0.0;
};

// The shape of the homogeneous solutions: trigonometric (q = η² − w2 < 0) with ωd = r, or
// exponential (q ≥ 0) with rates λ+ = −w2/(η + r) and λ− = −(η + r), r = √|q|.
class Shape {
 public:
  Shape(double eta, double w2);
  Basis at(double t) const;
  Basis at(const Zero& z) const;  // at z.t, from z.cos_rt, z.sin_rt when known
  // Of the homogeneous y with y(0), y'(0). Exponential shape: `slow` is y'(0) + (η + r) y(0),
  // 2r times the amplitude of the slow mode e^{λ+ t}, when the caller has it without
  // cancellation (NaN: formed here from y0, dy0).
  Zero next_zero(double y0, double dy0, double slow = NAN) const;
  double lambda_plus() const { return lp_; }  // λ+ = r − η (exponential shape)
  double eta() const { return eta_; }
  double w2() const { return w2_; }
  double r() const { return r_; }
  bool trig() const { return trig_; }

 private:
  Basis trig(double t, double cos_rt, double sin_rt) const;
  double i1(double t, double c, const Basis& b) const;
  double i1_taylor(double t) const;
  double eta_, w2_, r_, inv_r_, lp_;
  bool trig_;
};

struct Phase {
  double x = 0.0, v = 0.0;
};

// The motion from (x0, v0) at t = 0 on one branch.
class Motion {
 public:
  Motion(const Oscillator& o, double x0, double v0);
  Phase at(double t) const;
  Phase at(const Zero& z) const;  // at a zero of next_zero / next_turning (z.t finite)
  // Derivatives at t = 0: x'', x''', x'''' (every derivative of x is a homogeneous solution).
  double a0() const { return a0_; }
  double j0() const { return -2.0 * o_.eta * a0_ - o_.w2 * v0_; }
  double s0() const { return -2.0 * o_.eta * j0() - o_.w2 * a0_; }
  double accel(const Phase& s) const { return f_ - o_.w2 * (s.x - x0_) - 2.0 * o_.eta * s.v; }
  // x''' and x'''' at a state with x'' = a (resp. x''' = j): the ODE differentiated.
  double jerk(const Phase& s, double a) const { return -2.0 * o_.eta * a - o_.w2 * s.v; }
  double snap(double a, double j) const { return -2.0 * o_.eta * j - o_.w2 * a; }
  // x' = v0 y1' + f y1; its slow amplitude a0 + (η + r) v0 is f + λ+ v0 (λ+ = r − η), formed
  // without the cancellation of −2η v0 against (η + r) v0: in the damped dent (w2 = 0, λ+ = 0)
  // it is f itself, which a tiny f0 (below the rounding of η v0) would otherwise lose.
  Zero next_turning() const { return shape_.next_zero(v0_, a0_, f_ + shape_.lambda_plus() * v0_); }
  Zero next_zero(double y0, double dy0) const { return shape_.next_zero(y0, dy0); }
  // Sign of x' on the first monotone piece (0 when the point rests).
  int direction() const;
  // lim x(t), t → ∞, along a final monotone piece (±INFINITY when unbounded).
  double limit() const;
  // ∫0^t x'² dt in closed form (Lyapunov or exponential form; Gauss–Legendre on the closed
  // form where both would lose more than 3 digits).
  double speed_squared_integral(double t) const;
  double speed_squared_integral(double t, const Phase& at_t) const;  // at_t = at(t), known
  // ∫0^∞ x'² dt for a motion settling to rest (w2 > 0, η > 0; or w2 = β = 0, η > 0).
  double speed_squared_integral_to_rest() const;
  const Oscillator& oscillator() const { return o_; }
  const Shape& shape() const { return shape_; }
  double x0() const { return x0_; }
  double v0() const { return v0_; }

 private:
  double lyapunov(double v, double a, double& mag) const;
  double exponential_square(double t, double& mag) const;
  double speed_squared_quadrature(double t) const;
  Oscillator o_;
  Shape shape_;
  double x0_, v0_, f_, a0_;
};

}  // namespace luding::analytic
