// Collision stress grid: the exact solver (method "exact") against the default GSL method
// (rk8pd, rel_tol 1e-10) over kp/k1 ∈ [1 + 1e-9, 1e6], kc/k1 ∈ [0, 1e3], φf ∈ [1e-6, 1],
// v0 ∈ [1e-9, 1e3] m/s, e ∈ (0.05, 1], f0 = 0 and ≠ 0, sphere–wall and sphere–sphere.
// Every run must finish in well under a second of CPU, never produce NaN/inf, and the two
// methods must agree (relative 1e-8 on contact time, max overlap and the energies, 1e-8 κ on e²
// where κ = dynamic / impact energy, see stress.hpp; the contact time only where κ ε < 1, below
// which the number of bounces in an f0 well is decided by rounding) or refuse with an exception.
// Undamped f0 = 0 points are checked against the closed forms of model.md §4 too.
// A refusal is accepted when it names a real limit of a chattering capture (max_events) — the
// exact solver is the reference: where it gives a result, rk8pd must give the same. Each run is
// in a child with a 1 s CPU limit (runner.hpp), so a run that never ends fails instead of hanging.
// Default: every 13th point of the grid (200 points); `test_stress "[.long]"` runs all 2592.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cstdio>
#include <vector>

#include "runner.hpp"

using namespace stress;

namespace {
std::vector<Point> grid(int stride) {
  std::vector<Point> out;
  int i = 0;
  for (double kp : {1.0 + 1e-9, 1.1, 5.0, 1e6})
    for (double kc : {0.0, 0.5, 1e3})
      for (double phi : {1e-6, 0.05, 1.0})
        for (double v : {1e-9, 1e-5, 1e-2, 1.0, 30.0, 1e3})
          for (double e : {0.06, 0.5, 1.0})
            for (bool f0 : {false, true})
              for (bool wall : {true, false}) {
                if (i++ % stride != 0) continue;
                Point x;
                x.kp_ratio = kp;
                x.kc_ratio = kc;
                x.phi_f = phi;
                x.v0 = v;
                x.e = e;
                x.f0 = f0;
                x.g = wall ? sphere_wall() : sphere_sphere();
                out.push_back(x);
              }
  return out;
}

std::string describe(const Point& x) {
  char b[200];
  std::snprintf(b, sizeof b, "kp/k1 %.10g kc/k1 %g phi_f %g v0 %g e %g f0 %s %s", x.kp_ratio, x.kc_ratio, x.phi_f, x.v0,
                x.e, x.f0 ? "on" : "off", x.g.wall ? "wall" : "pair");
  return b;
}

struct Summary {
  int points = 0, refused_exact = 0, refused_gsl = 0, stuck = 0, closed_checked = 0, undetermined = 0;
  double worst_e2 = 0, worst_tc = 0, worst_dmax = 0, worst_energy = 0, worst_closed = 0, slowest = 0;
  std::string worst_at, slowest_at;
};

bool names_a_limit(const Run& r) { return r.error.find("max_events") != std::string::npos; }

void check_point(const Point& x, Summary& s) {
  const model::LawParams p = law(x);
  const model::Scene sc = scene(x);
  const Run ex = run_limited(p, sc, "exact"), gs = run_limited(p, sc, "rk8pd");
  const std::string at = describe(x);
  INFO(at);
  INFO("exact: " << (ex.ok ? "ok" : ex.error) << "; rk8pd: " << (gs.ok ? "ok" : gs.error));
  ++s.points;
  for (const Run* r : {&ex, &gs}) {
    CHECK_FALSE(r->killed);  // every run finishes in well under a second
    if (r->cpu_seconds > s.slowest) s.slowest = r->cpu_seconds, s.slowest_at = at;
    if (r->ok) CHECK(all_finite(r->r));
  }
  s.refused_exact += !ex.ok;
  s.refused_gsl += !gs.ok;
  if (!ex.ok) {
    CHECK(names_a_limit(ex));  // the exact solver refuses only at a real limit
    return;
  }
  CHECK(gs.ok);  // where the exact solver has the answer, rk8pd must find it too
  if (!gs.ok) return;
  s.stuck += ex.r.stuck;
  Diff d = compare(p, gs.r, ex.r);
  CHECK(d.same_outcome);
  CHECK(d.e2 <= 1e-8);
  // κ ε ≥ 1: the exit speed is the root of a difference of energies κ times the impact energy,
  // below their rounding (e.g. kp/k1 = 1 + 1e-9 with f0 at v0 = 1e-9: k2 = k1 to round-off, an
  // elastic bounce in a well 5e16 times deeper than the impact energy). Whether the pair leaves
  // the range after the first bounce or re-enters is then decided by the sign of that rounding,
  // in each engine its own: the number of bounces, hence the contact time, is undetermined (e²
  // is checked relative to κ above, as everywhere).
  if (d.kappa * DBL_EPSILON < 1.0)
    CHECK(d.contact_time <= 1e-8);
  else
    ++s.undetermined;
  CHECK(d.max_overlap <= 1e-8);
  CHECK(d.energy <= 1e-8);
  if (!(d.kappa * DBL_EPSILON < 1.0)) d.contact_time = 0.0;  // not a disagreement: see above
  if (d.worst() > std::fmax(std::fmax(s.worst_e2, s.worst_tc), std::fmax(s.worst_dmax, s.worst_energy)))
    s.worst_at = at;
  s.worst_e2 = std::fmax(s.worst_e2, d.e2);
  if (d.kappa * DBL_EPSILON < 1.0) s.worst_tc = std::fmax(s.worst_tc, d.contact_time);
  s.worst_dmax = std::fmax(s.worst_dmax, d.max_overlap);
  s.worst_energy = std::fmax(s.worst_energy, d.energy);
  if (x.e == 1.0 && !x.f0) {  // §4 closed forms: undamped, f0 = 0, no non-contact range
    const double e2 = e2_closed(p, sc.pair.m_eff, x.v0);
    const double got = ex.r.stuck ? 0.0 : ex.r.restitution * ex.r.restitution;
    ++s.closed_checked;
    CHECK(ex.r.stuck == (e2 <= 0.0));
    CHECK(std::fabs(got - std::fmax(e2, 0.0)) <= 1e-10);
    s.worst_closed = std::fmax(s.worst_closed, std::fabs(got - std::fmax(e2, 0.0)));
  }
}

void report(const char* name, const Summary& s) {
  std::printf(
      "stress %s: %d points (%d stuck, %d with kappa eps >= 1), refused: exact %d, rk8pd %d; worst "
      "exact-vs-rk8pd |de2| %.2e, contact time %.2e, max overlap %.2e, energies %.2e (at %s); closed form "
      "(%d points) %.2e; "
      "slowest run %.3f s CPU (%s)\n",
      name, s.points, s.stuck, s.undetermined, s.refused_exact, s.refused_gsl, s.worst_e2, s.worst_tc, s.worst_dmax,
      s.worst_energy, s.worst_at.c_str(), s.closed_checked, s.worst_closed, s.slowest, s.slowest_at.c_str());
}
}  // namespace

TEST_CASE("collision grid, reduced: exact against rk8pd", "[collide][grid]") {
  Summary s;
  for (const Point& x : grid(13)) check_point(x, s);
  report("grid (every 13th point)", s);
}

TEST_CASE("collision grid, full: exact against rk8pd", "[.long][collide][grid]") {
  Summary s;
  for (const Point& x : grid(1)) check_point(x, s);
  report("grid (full)", s);
}
