// Event location of the GSL loop (docs/integrator.md §2 "Location", §10): the earliest armed
// crossing of an accepted step, refined on the integrated trajectory — one re-integration to the
// interpolant's estimate, then the Taylor polynomial of that state, or Newton on re-integrations.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <gsl/gsl_errno.h>

#include "loop.hpp"

namespace luding::integrate::detail {

namespace {
constexpr int kNewtonIterations = 8;  // then bisection (converges on jumps too)
}  // namespace

// The crossing chosen on estimates may, once refined, come after another guard's crossing:
// then that one is the earliest; re-check the shortened step until the choice is stable.
// Crossings closer than kTie of the step are simultaneous: a normal switch then goes first
// (e.g. on the adhesive branch A = F_n + kc δ − f0 = γ δ' vanishes exactly with δ').
EventLoop::Located EventLoop::locate_earliest(Hit hit, double ta, const State& ya, const Quintic& q) {
  constexpr double kTie = 1e-9;
  Point at = locate(hit, ta, ya, q.h);
  const double& t = at.t;
  const State& y = at.y;
  for (int round = 0; round < 6; ++round) {
    double fa[kMaxDim], fb[kMaxDim];
    ctx_.rhs(ya.data(), fa);
    ctx_.rhs(y.data(), fb);
    const Quintic qs = hermite(t - ta, ya[X], ya[V], fa[V], y[X], y[V], fb[V]);
    std::optional<Hit> earlier;
    for (const bool tangential : {false, true}) {
      ArmedList some = armed_;
      for (std::size_t i = 0; i < some.size(); ++i)
        some[i].kind_disabled = static_cast<int>(i) == hit.index || some[i].tangential != tangential;
      const std::optional<Hit> c = first_crossing(env(), some, ya.data(), y.data(), qs);
      if (!c) continue;
      if (c->s > 1.0 - kTie) {  // simultaneous
        if (!tangential && armed_[hit.index].tangential) return {c->index, at};
        continue;
      }
      if (!earlier || c->s < earlier->s) earlier = c;
    }
    if (!earlier) return {hit.index, at};
    const double f = (t - ta) / q.h;  // fractions of the shortened step → of the whole step
    const Hit h = {earlier->index, earlier->s * f, earlier->lo * f, earlier->hi * f};
    const Point p = locate(h, ta, ya, q.h);
    if (!(p.t < t)) return {hit.index, at};
    hit = h;
    at = p;
  }
  return {hit.index, at};
}

EventLoop::State EventLoop::integrate_to(double ta, const State& ya, double t) {
  State y = ya;
  if (!(t > ta)) return y;
  if (one_step_) {
    // Explicit Runge–Kutta: one step of the stepper from the start of an accepted step to a time
    // inside it. Shorter than the accepted step, it is within the tolerance that step met (its
    // error is O(h^{p+1})), and lands exactly: what the driver did, without its control and a
    // remainder step of an ulp when ta + (t − ta) rounds below t (2.4 driver steps per event).
    double err[kMaxDim];
    const int st = gsl_odeiv2_step_apply(refine_->s, ta, t - ta, y.data(), err, nullptr, nullptr, &sys_);
    if (ctx_.error) std::rethrow_exception(std::exchange(ctx_.error, nullptr));
    if (st == GSL_SUCCESS) return y;
    y = ya;  // a non-finite trial state: the driver's control shortens the step
  }
  double tt = ta;
  check(gsl_odeiv2_driver_reset_hstart(refine_, t - ta), "odeiv2_driver_reset_hstart");
  check(gsl_odeiv2_driver_apply(refine_, &tt, t, y.data()), "odeiv2_driver_apply (event)");
  // evolve_apply lands on t1 when its last step is clamped; a step that just fits may round
  // to an ulp beyond it.
  if (std::fabs(tt - t) > 8.0 * 2.2e-16 * std::fabs(t))
    throw std::runtime_error("collide_gsl: event re-integration stopped short of its end time");
  return y;
}

EventLoop::Point EventLoop::locate(const Hit& hit, double ta, const State& ya, double h) {
  const Armed& a = armed_[hit.index];
  const GuardEnv e = env();
  const int dir = a.direction();
  double lo = ta + hit.lo * h, hi = ta + hit.hi * h;
  double t = ta + hit.s * h;
  State y;
  const double tol = 4.0 * 2.2e-16 * (std::fabs(t) + h);
  for (int it = 0; it < 120; ++it) {
    y = integrate_to(ta, ya, t);
    const double g = e.value(a, y.data());
    if (g == 0.0) return {t, y};
    (dir * g >= 0.0 ? hi : lo) = t;
    if (!a.tangential) {
      if (const std::optional<Point> p = taylor_root(a, lo, hi, tol, {t, y})) return *p;
    }
    // Newton on τ with dg/dτ = ∇g · ẏ by a central difference along the flow.
    double f[kMaxDim];
    ctx_.rhs(y.data(), f);
    const double eps = 1e-6 * h;
    State yp = y, ym = y;
    for (int i = 0; i < ctx_.dim(); ++i) {
      yp[i] += eps * f[i];
      ym[i] -= eps * f[i];
    }
    const double dg = (e.value(a, yp.data()) - e.value(a, ym.data())) / (2.0 * eps);
    double tn = t - g / dg;
    if (std::isfinite(tn) && std::fabs(tn - t) <= tol) {  // converged to round-off
      if (tn != t) y = integrate_to(ta, ya, t = tn);
      return {t, y};
    }
    // Safeguard: bisect when Newton leaves the bracket, and after a few iterations (a switching
    // function that jumps — S where A = 0 flips sign(A) — makes Newton crawl).
    if (!(tn > lo && tn < hi) || it >= kNewtonIterations) tn = 0.5 * (lo + hi);
    if (hi - lo <= tol) return {hi, integrate_to(ta, ya, hi)};
    t = tn;
  }
  throw std::runtime_error("collide_gsl: event location did not converge");
}

// The crossing near an integrated state y(t), on its Taylor polynomial y + δ ẏ + ½ δ² ÿ (ÿ = J ẏ,
// the analytic Jacobian): accepted without another re-integration when the root is so close that
// the truncation (Ω δ)³/6, Ω twice the branch's fastest rate (≥ 1), is below ~1e-16 relative,
// i.e. round-off — the Hermite estimate of a step is usually 1e-8 of it. The switching
// functions of the normal guards are smooth (linear in δ, δ'), so Newton on the polynomial
// converges in two iterations; tangential guards (S jumps with sign A) never come here.
std::optional<EventLoop::Point> EventLoop::taylor_root(const Armed& a, double lo, double hi, double tol,
                                                       const Point& near) {
  const int n = ctx_.dim();
  const double t = near.t;
  const State& y = near.y;
  double f[kMaxDim], J[kMaxDim * kMaxDim], acc[kMaxDim];
  ctx_.rhs(y.data(), f);
  ctx_.jacobian(y.data(), J);
  for (int i = 0; i < n; ++i) {
    acc[i] = 0.0;
    for (int j = 0; j < n; ++j) acc[i] += J[i * n + j] * f[j];
  }
  const double omega = 2.0 * std::max(1.0, std::isfinite(cap_) ? kCapFraction * M_PI / cap_ : 0.0);
  const double reach = 1e-5 / omega;  // (Ω δ)³ ≤ 1e-15
  const GuardEnv e = env();
  auto at = [&](double d, double dd) {  // the polynomial at δ = d, moved by dd along its tangent
    State p = y;
    for (int i = 0; i < n; ++i) p[i] += d * f[i] + 0.5 * d * d * acc[i] + dd * (f[i] + d * acc[i]);
    return p;
  };
  double d = 0.0;
  for (int it = 0; it < 4; ++it) {
    const double g = e.value(a, at(d, 0.0).data()), eta = 1e-6 * reach;
    const double dg = (e.value(a, at(d, eta).data()) - e.value(a, at(d, -eta).data())) / (2.0 * eta);
    const double dn = d - g / dg;
    if (!std::isfinite(dn) || std::fabs(dn) > reach) return std::nullopt;
    const bool converged = std::fabs(dn - d) <= tol;
    d = dn;
    if (!converged) continue;
    if (!(t + d > lo && t + d <= hi)) return std::nullopt;
    return Point{t + d, at(d, 0.0)};
  }
  return std::nullopt;
}

}  // namespace luding::integrate::detail
