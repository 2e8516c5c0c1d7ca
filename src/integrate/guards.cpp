#include "guards.hpp"

#include <algorithm>
#include <cmath>

#include "state.hpp"

namespace luding::integrate::detail {

double GuardEnv::value_xv(const model::Guard& g, double x, double v) const {
  const double gamma = ctx->bf.g_at(v) * sc->gamma_unit();
  return model::switch_value(*p, *h, g.kind, x * sc->D, v * sc->v0, gamma);
}

double GuardEnv::value(const Armed& a, const double* y) const {
  if (a.tangential) return tangential_switch_value(ctx->tm, ctx->bf, ctx->ts, a.tang.kind, y);
  return value_xv(a, y[X], y[V]);
}

ArmedList armed_guards(const GuardEnv& env, model::Branch b, const double* y) {
  ArmedList out;
  const model::Guards gs = model::guards(*env.p, *env.h, b);
  for (int i = 0; i < gs.count; ++i) {
    Armed a;
    a.normal = gs.list[i];
    if (model::is_level(a.normal.kind)) a.level = model::level(*env.p, *env.h, a.normal.kind);
    out.push_back(a);
  }
  // Turning points that end no branch but where capture is checked: δ' ↑ 0 on the kp line, and
  // below the line with reset `none` (no turning guard there).
  const bool none = env.p->conv.adhesive_reset == model::AdhesiveReset::none;
  const bool below = b == model::Branch::adhesive || b == model::Branch::free;
  if (b == model::Branch::plastic_limit || (none && !model::clipping(*env.p) && below)) {
    Armed a;
    a.normal = {model::Switch::turning, +1, b};
    a.silent = true;
    out.push_back(a);
  }
  if (env.ctx->oblique) {
    TGuard tg[kMaxTangentialGuards];
    const int n = tangential_guards(env.ctx->tm, env.ctx->bf, env.ctx->ts, y, tg);
    for (int i = 0; i < n; ++i) {
      Armed a;
      a.tangential = true;
      a.tang = tg[i];
      out.push_back(a);
    }
  }
  return out;
}

namespace {
constexpr double kNodeMargin = 0.25;

struct Node {
  double s, x, v;
};

// Split [0, 1] at the turning point of δ inside the step (at most one: the step is capped to a
// fraction of the branch period, docs/integrator.md).
int monotone_nodes(const double* ya, const double* yb, const Quintic& q, Node* n) {
  n[0] = {0.0, ya[X], ya[V]};
  int count = 1;
  if (ya[V] != 0.0 && ya[V] * yb[V] < 0.0) {
    const int dir = ya[V] > 0.0 ? -1 : +1;
    const double s = bisect_crossing([&](double t) { return q.v(t); }, 0.0, 1.0, dir);
    n[count++] = {s, q.x(s), q.v(s)};
  }
  n[count++] = {1.0, yb[X], yb[V]};
  return count;
}

std::optional<Hit> normal_crossing(const GuardEnv& env, const Armed& a, const Node* n, int count, const Quintic& q) {
  const model::Guard& g = a.normal;
  for (int j = 0; j + 1 < count; ++j) {
    const double g0 = env.value_xv(a, n[j].x, n[j].v), g1 = env.value_xv(a, n[j + 1].x, n[j + 1].v);
    if (!(g.direction * g0 < 0.0 && g.direction * g1 >= 0.0)) continue;
    auto f = [&](double s) { return env.value_xv(a, q.x(s), q.v(s)); };
    Hit h;
    h.s = bisect_crossing(f, n[j].s, n[j + 1].s, g.direction);
    // A node inside the step (the turning point) is only known on the interpolant: widen the
    // bracket there so that the re-integrated crossing stays inside it.
    h.lo = j == 0 ? 0.0 : std::max(0.0, n[j].s - kNodeMargin);
    h.hi = j + 2 == count ? 1.0 : std::min(1.0, n[j + 1].s + kNodeMargin);
    return h;
  }
  return std::nullopt;
}
}  // namespace

std::optional<Hit> first_crossing(const GuardEnv& env, const ArmedList& armed, const double* ya, const double* yb,
                                  const Quintic& q) {
  Node nodes[3];
  const int count = monotone_nodes(ya, yb, q, nodes);
  std::optional<Hit> best;
  for (int i = 0; i < static_cast<int>(armed.size()); ++i) {
    if (armed[i].kind_disabled) continue;
    std::optional<Hit> h;
    if (!armed[i].tangential) {
      h = normal_crossing(env, armed[i], nodes, count, q);
    } else {
      const double ga = env.value(armed[i], ya), gb = env.value(armed[i], yb);
      const int d = armed[i].direction();
      if (d * ga < 0.0 && d * gb >= 0.0) h = Hit{-1, ga / (ga - gb), 0.0, 1.0};
    }
    if (h && (!best || h->s < best->s)) {
      best = h;
      best->index = i;
    }
  }
  return best;
}

}  // namespace luding::integrate::detail
