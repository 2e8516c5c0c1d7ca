#include "oscillator.hpp"

#include <algorithm>
#include <array>

namespace luding::analytic {

namespace {
int sign(double x) { return (x > 0.0) - (x < 0.0); }

// ∫0^t e^{λτ} dτ, stable for every λ (expm1).
double phi(double lambda, double t) { return lambda == 0.0 ? t : std::expm1(lambda * t) / lambda; }

// 10-point Gauss–Legendre rule on [−1, 1] (nodes ±x_i, weights w_i).
constexpr double kNode[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845,
                             0.9739065285171717};
constexpr double kWeight[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820, 0.1494513491505806,
                               0.0666713443086881};
// 1/n for the Taylor series of I1 (rounded once, at compile time).
constexpr int kTerms = 60;
constexpr std::array<double, kTerms> inverses() {
  std::array<double, kTerms> a{};
  for (int n = 1; n < kTerms; ++n) a[n] = 1.0 / n;
  return a;
}
constexpr std::array<double, kTerms> kInverse = inverses();
}  // namespace

Shape::Shape(double eta, double w2) : eta_(eta), w2_(w2) {
  const double q = eta * eta - w2;  // discriminant; the solutions are analytic in q
  trig_ = q < 0.0;
  r_ = std::sqrt(std::fabs(q));
  inv_r_ = r_ > 0.0 ? 1.0 / r_ : INFINITY;
  lp_ = (trig_ || eta + r_ == 0.0) ? 0.0 : -w2 / (eta + r_);  // λ+ without cancellation
}

Basis Shape::at(const Zero& z) const {
  return trig_ && !std::isnan(z.cos_rt) ? trig(z.t, z.cos_rt, z.sin_rt) : at(z.t);
}

Basis Shape::trig(double t, double cos_rt, double sin_rt) const {
  Basis b;
  const double e = eta_ == 0.0 ? 1.0 : std::exp(-eta_ * t);
  const double c = e * cos_rt;  // e^{−ηt} cos(rt)
  b.y1 = e * sin_rt * inv_r_;
  b.dy1 = c - eta_ * b.y1;
  b.i1 = i1(t, c, b);
  return b;
}

Basis Shape::at(double t) const {
  if (trig_) return trig(t, std::cos(r_ * t), std::sin(r_ * t));
  Basis b;
  double c;  // e^{−ηt} cosh(rt)
  if (eta_ == 0.0) {
    // Undamped, k ≤ 0: cosh and sinh/r from one expm1 (exact for small rt).
    const double em = std::expm1(r_ * t), inv = 0.5 / (1.0 + em);
    c = 1.0 + em * em * inv;
    b.y1 = r_ > 0.0 ? em * (em + 2.0) * inv * inv_r_ : t;
  } else {
    // e^{−ηt} sinh(rt)/r = e^{λ+ t} (1 − e^{−2rt})/(2r): expm1 keeps r → 0 (critical) exact.
    const double ep = std::exp(lp_ * t), em2 = std::expm1(-2.0 * r_ * t);
    c = 0.5 * ep * (2.0 + em2);
    b.y1 = ep * (r_ > 0.0 ? -0.5 * em2 * inv_r_ : t);
  }
  b.dy1 = c - eta_ * b.y1;
  b.i1 = i1(t, c, b);
  return b;
}

// I1 = ∫0^t y1 = (1 − y0)/w2 with y0 = y1' + 2η y1, evaluated where it does not cancel.
double Shape::i1(double t, double c, const Basis& b) const {
  if (eta_ == 0.0) {
    // Undamped: (1 − cos)/r² = sin²/(r² (1 + cos)), (cosh − 1)/r² = sinh²/(r² (cosh + 1)).
    return c >= 0.0 ? b.y1 * b.y1 / (1.0 + c) : (1.0 - c) / w2_;
  }
  const double a = eta_ * t, rt = r_ * t;
  if (std::max(a, rt) < 0.5) return i1_taylor(t);
  // Here 1 − y0 ≥ 0.07 on a piece (rt ≤ π; w2 ≥ 3/4 η² when rt < 1/4 ≤ a/2): ≤ 1.2 digits lost.
  if (trig_ || rt < 0.25) return (1.0 - (b.dy1 + 2.0 * eta_ * b.y1)) / w2_;
  return (phi(lp_, t) - phi(-(eta_ + r_), t)) / (2.0 * r_);  // divided difference, rt ≥ 1/4
}

// I1 = Σ d_n t^n/n! with d_2 = 1, d_n = −2η d_{n−1} − w2 d_{n−2} (the ODE at t = 0). The
// divisions by n are multiplications by 1/n from a table (two divisions per term were a quarter
// of a damped collision's time).
double Shape::i1_taylor(double t) const {
  double prev2 = 0.0, prev = 0.5 * t * t, sum = prev;
  const double at = 2.0 * eta_ * t, wt = w2_ * t * t;
  for (int n = 3; n < kTerms; ++n) {
    const double c = (-at * prev - wt * prev2 * kInverse[n - 1]) * kInverse[n];
    sum += c;
    if (std::fabs(c) <= 1e-17 * std::fabs(sum) && std::fabs(prev) <= 1e-17 * std::fabs(sum)) break;
    prev2 = prev;
    prev = c;
  }
  return sum;
}

// y = e^{−ηt} [A C(t) + B S(t)], A = y(0), B = y'(0) + η y(0), C = cos | cosh, S = sin/r | sinh/r.
Zero Shape::next_zero(double y0, double dy0, double slow) const {
  Zero z;
  const double A = y0, B = dy0 + eta_ * y0;
  if (trig_) {
    if (A == 0.0 && B == 0.0) return z;
    z.period = M_PI * inv_r_;
    z.direction = -(A != 0.0 ? sign(A) : sign(B));
    if (A == 0.0) {
      z.t = z.period, z.cos_rt = -1.0, z.sin_rt = 0.0;
      return z;
    }
    // A cos + (B/r) sin = R sin(rt + φ): the first positive zero without π − φ cancellation,
    // rt = atan2(Y, X), so cos(rt) = X/ρ and sin(rt) = Y/ρ (ρ = √(X² + Y²)).
    const double X = -sign(A) * B, Y = std::fabs(A) * r_;
    z.t = std::atan2(Y, X) * inv_r_;
    if (!(z.t > 0.0)) {
      z.t = std::fabs(A / B);  // A denormal against B: the zero is at ~0+
      return z;
    }
    const double rho = std::sqrt(X * X + Y * Y);
    if (rho > 0.0 && std::isfinite(rho)) z.cos_rt = X / rho, z.sin_rt = Y / rho;
    return z;
  }
  if (A == 0.0 || B == 0.0) return z;                           // only the zero at t = 0, or none (cosh > 0)
  const double tau0 = -A / B;                                   // tanh(rt)/r = −A/B
  const double w = (std::isnan(slow) ? B + A * r_ : slow) / B;  // 1 − tanh(rt)
  if (!(tau0 > 0.0) || !(w > 0.0)) return z;
  const double zz = r_ * tau0;
  z.t = zz < 0.5 ? (zz == 0.0 ? tau0 : tau0 * std::atanh(zz) / zz) : 0.5 * std::log((1.0 + zz) / w) / r_;
  z.direction = -sign(A);
  return z;
}

Motion::Motion(const Oscillator& o, double x0, double v0)
    : o_(o), shape_(o.eta, o.w2), x0_(x0), v0_(v0), f_(o.beta - o.w2 * x0), a0_(f_ - 2.0 * o.eta * v0) {}

Phase Motion::at(double t) const {
  const Basis b = shape_.at(t);
  return {x0_ + v0_ * b.y1 + f_ * b.i1, v0_ * b.dy1 + f_ * b.y1};
}

Phase Motion::at(const Zero& z) const {
  const Basis b = shape_.at(z);
  return {x0_ + v0_ * b.y1 + f_ * b.i1, v0_ * b.dy1 + f_ * b.y1};
}

int Motion::direction() const { return v0_ != 0.0 ? sign(v0_) : sign(a0_); }

double Motion::limit() const {
  const int dir = direction();
  if (dir == 0) return x0_;
  if (o_.w2 > 0.0) return o_.beta / o_.w2;  // damped: settles at the equilibrium
  if (o_.w2 == 0.0 && o_.beta == 0.0 && o_.eta > 0.0) return x0_ + v0_ / (2.0 * o_.eta);
  return dir * INFINITY;
}

// ∫0^t x'² = V(x'(0), x''(0)) − V(x'(t), x''(t)) with dV/dt = −x'² along every solution
// (any sign of w2, η > 0, w2 ≠ 0). `mag` gets the size of its terms (the rounding scale).
double Motion::lyapunov(double v, double a, double& mag) const {
  const double e = o_.eta, w = o_.w2;
  const double t1 = v * v * (e / w + 0.25 / e), t2 = v * a / w, t3 = a * a / (4.0 * e * w);
  mag += std::fabs(t1) + std::fabs(t2) + std::fabs(t3);
  return t1 + t2 + t3;
}

// q > 0: x' = α+ e^{λ+ t} + α− e^{λ− t} (no equilibrium involved), squared and integrated.
double Motion::exponential_square(double t, double& mag) const {
  const double r = shape_.r(), lm = -(o_.eta + r), lp = -o_.w2 / (o_.eta + r);
  const double ap = (a0_ - lm * v0_) / (2.0 * r), am = v0_ - ap;
  const double t1 = ap * ap * phi(2.0 * lp, t), t2 = 2.0 * ap * am * phi(lp + lm, t);
  const double t3 = am * am * phi(2.0 * lm, t);
  mag = std::fabs(t1) + std::fabs(t2) + std::fabs(t3);
  return t1 + t2 + t3;
}

double Motion::speed_squared_integral(double t) const { return speed_squared_integral(t, at(t)); }

double Motion::speed_squared_integral(double t, const Phase& e) const {
  if (t <= 0.0) return 0.0;
  if (o_.eta > 0.0 && o_.w2 == 0.0 && o_.beta == 0.0) {
    return v0_ * v0_ * phi(-4.0 * o_.eta, t);  // free drift: x' = v0 e^{−2ηt}
  }
  // Accept a closed form when its rounding (ε × the size of its terms) stays below 1e3 ε of the
  // result or of the energy scale (2η × 0.25/η = 1/2, the scaled impact energy).
  const double scale = o_.eta > 0.0 ? 0.25 / o_.eta : 0.0;
  double mag = 0.0;
  if (o_.eta > 0.0 && o_.w2 != 0.0) {
    const double res = lyapunov(v0_, a0_, mag) - lyapunov(e.v, accel(e), mag);
    if (mag <= 1e3 * std::fmax(std::fabs(res), scale)) return res;
  }
  if (!shape_.trig() && shape_.r() > 0.0) {
    const double res = exponential_square(t, mag);
    if (mag <= 1e3 * std::fmax(std::fabs(res), scale)) return res;
  }
  return speed_squared_quadrature(t);
}

// Composite 10-point Gauss–Legendre on the closed form, panels short against every rate.
double Motion::speed_squared_quadrature(double t) const {
  const double rate = 2.0 * (o_.eta + shape_.r() + std::sqrt(std::fabs(o_.w2)));
  const int n = std::clamp(static_cast<int>(std::ceil(rate * t)) + 1, 1, 4096);
  const double h = t / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double mid = (k + 0.5) * h;
    for (int i = 0; i < 5; ++i) {
      const double vl = at(mid - 0.5 * h * kNode[i]).v, vr = at(mid + 0.5 * h * kNode[i]).v;
      sum += kWeight[i] * (vl * vl + vr * vr);
    }
  }
  return 0.5 * h * sum;
}

double Motion::speed_squared_integral_to_rest() const {
  if (o_.w2 == 0.0) return v0_ * v0_ / (4.0 * o_.eta);
  double mag = 0.0;
  return lyapunov(v0_, a0_, mag);  // V(∞) = 0 for a stable motion
}

}  // namespace luding::analytic
