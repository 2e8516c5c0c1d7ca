#include "curve.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "model/law.hpp"
#include "model/switching.hpp"

namespace luding::engine {

const char* vertex_kind_name(VertexKind k) {
  switch (k) {
    case VertexKind::start: return "start";
    case VertexKind::branch_change: return "branch_change";
    case VertexKind::turning_point: return "turning_point";
    case VertexKind::end: return "end";
  }
  return "branch_change";
}

namespace {
using model::Branch;
using model::History;

struct Walker {
  const model::LawParams& p;
  History h;
  double scale;  // length scale for level tolerances (δ*)

  double tol(double delta) const { return 1e-12 * std::max(scale, std::fabs(delta)); }

  // model::level of every level switch, cached per history (asked ~15 times per vertex).
  double level_of(model::Switch k) const {
    if (!(cache_dmax == h.delta_max)) {
      for (model::Switch q : kLevelSwitches) cache[int(q)] = model::level(p, h, q);
      cache_dmax = h.delta_max;
    }
    return cache[int(k)];
  }
  static constexpr model::Switch kLevelSwitches[] = {model::Switch::reload, model::Switch::adhesion,
                                                     model::Switch::plastic_limit, model::Switch::contact,
                                                     model::Switch::range};
  mutable double cache[7] = {};
  mutable double cache_dmax = NAN;

  // A level within a few ulp of δ is the level δ sits on (the round-off of a reset or of the
  // arithmetic that put δ there), not one ahead.
  static bool ahead(double level, double delta, int s) {
    const double d = (level - delta) * s;
    return d > 16.0 * DBL_EPSILON * std::max(std::fabs(level), std::fabs(delta));
  }

  // Nearest switching level of ANY branch beyond δ in direction s (history uncommitted): no
  // branch changes strictly between δ and it, so a probe short of it sees the branch entered.
  // The level switches of the table's guards (whichever branch arms them): δmax (or δ* on the kp
  // line), δmin, δ*, 0, −δc.
  double nearest_structure(double delta, int s) const {
    double best = s > 0 ? INFINITY : -INFINITY;
    for (model::Switch k : kLevelSwitches) {
      const double level = level_of(k);
      if (ahead(level, delta, s)) best = s > 0 ? std::min(best, level) : std::max(best, level);
    }
    return best;
  }

  // Branch of a point itself (no motion through it): the law's inside the contact, else outside.
  Branch branch_at(const model::HysteresisResult& r, double delta) const {
    return delta > 0.0 ? r.branch : model::branch_outside(p, delta);
  }

  // Branch entered when moving from δ in direction s: probe beyond δ, but never past the next
  // structural level (δmin, δ0, 0, −δc may be far below the 1e-12 δ* tolerance).
  Branch moving_branch(double delta, int s) const {
    const double next = nearest_structure(delta, s);
    double step = tol(delta);
    if (std::isfinite(next)) step = std::min(step, 0.5 * std::fabs(next - delta));
    const double x = delta + s * step;
    return branch_at(model::hysteretic_force(p, h, x), x);
  }

  // Nearest level beyond δ in direction s where the branch moved on ends (switching table).
  double next_level(double delta, int s) const {
    const Branch b = moving_branch(delta, s);
    const model::Guards gs = model::guards(p, h, b);
    double best = s > 0 ? INFINITY : -INFINITY;
    for (int i = 0; i < gs.count; ++i) {
      const model::Guard& g = gs.list[i];
      if (g.direction != s || !model::is_level(g.kind)) continue;
      const double level = level_of(g.kind);
      if (!ahead(level, delta, s)) continue;
      best = s > 0 ? std::min(best, level) : std::max(best, level);
    }
    return best;
  }

  double total_force(double f_hys, double delta) const {
    return delta > 0.0 ? f_hys + p.f0 : model::non_contact_force(p, delta);
  }

  // Total force at δ = 0 seen from the side s (+1: contact side, the limit f0 of eq. 7).
  double force_at_zero(int side) const { return side > 0 ? p.f0 : model::non_contact_force(p, 0.0); }

  // Move to δ (monotone from the current point, no level in between) arriving in direction s_in,
  // commit the history; the vertex carries the branch continued on in direction s_next.
  void arrive(double delta, int s_in, int s_next, VertexKind kind, std::vector<Vertex>& out) {
    const Branch arriving = s_in != 0 ? moving_branch(delta, -s_in) : Branch::separated;
    const model::HysteresisResult r = model::hysteretic_force(p, h, delta);
    const double before = delta == 0.0 ? force_at_zero(-s_in) : total_force(r.force, delta);
    h = r.next;
    const Branch leaving =
        s_next != 0 ? moving_branch(delta, s_next) : (s_in != 0 ? arriving : branch_at(r, delta));  // a one-point path
    Vertex v{delta, before, r.force, h.delta_max, leaving, kind};
    // A jump (f0 at an unranged contact, a fixed_k2 reset moving the point): two vertices.
    const double after =
        delta == 0.0 ? force_at_zero(s_next) : total_force(model::hysteretic_force(p, h, delta).force, delta);
    if (s_next != 0 && s_in != 0 && std::fabs(after - before) > 1e-12 * (std::fabs(before) + p.kp * scale)) {
      out.push_back(v);
      v.force = after;
      v.f_hys = delta == 0.0 ? 0.0 : model::hysteretic_force(p, h, delta).force;
    }
    out.push_back(v);
  }
};

int direction(double from, double to) { return to > from ? 1 : (to < from ? -1 : 0); }

void densify(Curve& c, int n) {
  if (n < 2) return;
  for (std::size_t i = 0; i + 1 < c.vertices.size(); ++i) {
    const Vertex& a = c.vertices[i];
    const Vertex& b = c.vertices[i + 1];
    for (int k = 0; k < n; ++k) {
      Vertex v = a;
      const double s = double(k) / n;
      v.overlap = a.overlap + s * (b.overlap - a.overlap);
      v.force = a.force + s * (b.force - a.force);
      v.f_hys = a.f_hys + s * (b.f_hys - a.f_hys);
      c.points.push_back(v);
    }
  }
  if (!c.vertices.empty()) c.points.push_back(c.vertices.back());
}
}  // namespace

Curve quasi_static_curve(const model::LawParams& p, const std::vector<double>& path, int points_per_interval) {
  Curve c;
  if (path.empty()) return c;
  Walker w{p, {}, model::delta_star(p)};
  // The history starts virgin at δ = 0; a first point above 0 is reached by loading.
  const int s0 = path.size() > 1 ? direction(path[0], path[1]) : 0;
  w.arrive(path[0], 0, s0, VertexKind::start, c.vertices);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int s = direction(path[i - 1], path[i]);
    if (s == 0) continue;
    double cur = path[i - 1];
    for (;;) {
      const double level = w.next_level(cur, s);
      const bool end = s > 0 ? level >= path[i] : level <= path[i];
      cur = end ? path[i] : level;
      if (!end) {
        w.arrive(cur, s, s, VertexKind::branch_change, c.vertices);
        continue;
      }
      const int s_next = i + 1 < path.size() ? direction(path[i], path[i + 1]) : 0;
      const VertexKind kind = i + 1 < path.size() ? VertexKind::turning_point : VertexKind::end;
      w.arrive(cur, s, s_next, kind, c.vertices);
      break;
    }
  }
  densify(c, points_per_interval);
  return c;
}

}  // namespace luding::engine
