#pragma once
// Quintic Hermite interpolant of one step (numerics.md "GSL odeiv2"): x, x' and x'' are known
// at both ends (x'' from the branch force), so the overlap between the ends is known to ~h⁶ —
// enough to bracket every switching function; the crossing is then refined by re-integration.

namespace luding::integrate::detail {

struct Quintic {
  double c[6] = {0, 0, 0, 0, 0, 0};  // x(s) = Σ c_i s^i, s = (τ − τ_a)/h ∈ [0, 1]
  double h = 0.0;
  double x(double s) const { return c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5])))); }
  double v(double s) const {  // dx/dτ
    return (c[1] + s * (2 * c[2] + s * (3 * c[3] + s * (4 * c[4] + s * 5 * c[5])))) / h;
  }
  double a(double s) const {  // d²x/dτ²
    return (2 * c[2] + s * (6 * c[3] + s * (12 * c[4] + s * 20 * c[5]))) / (h * h);
  }
};

// Cubic Hermite interpolant from values and rates at both ends (the tangential state of an
// oblique trajectory between the ends of a step, for dense output only).
struct Cubic {
  double c[4] = {0, 0, 0, 0};  // y(s) = Σ c_i s^i, s ∈ [0, 1]
  double y(double s) const { return c[0] + s * (c[1] + s * (c[2] + s * c[3])); }
};
inline Cubic hermite3(double h, double ya, double da, double yb, double db) {
  const double d = yb - ya, ma = h * da, mb = h * db;
  return {{ya, ma, 3 * d - 2 * ma - mb, -2 * d + ma + mb}};
}

inline Quintic hermite(double h, double xa, double va, double aa, double xb, double vb, double ab) {
  Quintic q;
  q.h = h;
  q.c[0] = xa;
  q.c[1] = h * va;
  q.c[2] = 0.5 * h * h * aa;
  const double r0 = xb - q.c[0] - q.c[1] - q.c[2];
  const double r1 = h * vb - q.c[1] - 2 * q.c[2];
  const double r2 = h * h * ab - 2 * q.c[2];
  q.c[3] = 10 * r0 - 4 * r1 + 0.5 * r2;
  q.c[4] = -15 * r0 + 7 * r1 - r2;
  q.c[5] = 6 * r0 - 3 * r1 + 0.5 * r2;
  return q;
}

// The crossing of f on [lo, hi], where dir·f(lo) < 0 ≤ dir·f(hi), to round-off: the Illinois
// variant of regula falsi (superlinear on the smooth functions of an interpolant: ~10
// evaluations instead of ~55 bisections), keeping the bracket; plain bisection when the end
// values do not bracket (round-off of the interpolant at a node) or the secant leaves it.
template <class F>
double bisect_crossing(const F& f, double lo, double hi, int dir) {
  double flo = dir * f(lo), fhi = dir * f(hi);
  const bool bracket = flo < 0.0 && fhi >= 0.0;
  int side = 0;
  for (int i = 0; i < 200 && hi - lo > 1e-16 * (1.0 + hi); ++i) {
    double m = bracket ? (lo * fhi - hi * flo) / (fhi - flo) : 0.5 * (lo + hi);
    if (!(m > lo && m < hi) || i % 8 == 7) m = 0.5 * (lo + hi);  // guaranteed shrinking
    const double fm = dir * f(m);
    if (fm >= 0.0) {
      hi = m;
      fhi = fm;
      if (side > 0) flo *= 0.5;  // the same end twice: halve the other's weight (Illinois)
      side = 1;
    } else {
      lo = m;
      flo = fm;
      if (side < 0) fhi *= 0.5;
      side = -1;
    }
    if (fm == 0.0) break;
  }
  return hi;
}

}  // namespace luding::integrate::detail
