// Energy-ledger invariant (issue 12, item 4; ledger.hpp): every engine — exact, GSL (rk8pd),
// Verlet, oblique (rk8pd with friction) — closes impact = rebound + plastic + viscous + friction
// + left to 1e-9 of the larger of the impact energy and the largest account, over the reduced
// stress grid and at the extremes io/limits.hpp still accepts. A refusal must name a limit.
// Verlet is the DEM baseline, not a conservative scheme: its accounts (the dashpot on the
// half-step velocity, the exit speed of the discrete orbit) carry the scheme's first-order energy
// error, so it is held to ω_p dt = π / steps_per_period of the largest account (measured 2.1e-2 at
// N = 50), and in f0 wells (κ up to 2e3 here) only reported: measured up to 0.19 (open finding).
#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include "ledger.hpp"
#include "runner.hpp"

using namespace stress;

namespace {

constexpr double kLedgerTol = 1e-9;

struct Worst {
  double relative = 0.0;
  std::string at;
  int runs = 0, refused = 0;
  void report(const char* name) const {
    std::printf("ledger %s: %d runs (%d refused at a named limit), worst residual %.2e of the largest account (%s)\n",
                name, runs, refused, relative, at.c_str());
  }
};

void check_run(const model::LawParams& p, const model::Scene& s, const std::string& method, const std::string& at,
               Worst& w, bool assert_ledger = true) {
  const Run r = run_limited(p, s, method);
  INFO(method << " at " << at << ": " << (r.ok ? "ok" : r.error));
  CHECK_FALSE(r.killed);
  ++w.runs;
  if (!r.ok) {
    ++w.refused;
    CHECK((r.error.find("max_events") != std::string::npos || r.error.find("limit") != std::string::npos ||
           r.error.find("switches") != std::string::npos));
    return;
  }
  const Ledger l = ledger(r.r.energy);
  INFO("impact " << r.r.energy.impact << ", residual " << l.residual << ", largest account " << l.scale);
  CHECK(std::isfinite(l.residual));
  const bool verlet = method == "verlet";
  if (assert_ledger) CHECK(l.relative() <= (verlet ? M_PI / engine::SolverConfig{}.steps_per_period : kLedgerTol));
  if (l.relative() > w.relative) w.relative = l.relative(), w.at = method + " " + at;
}

model::Scene oblique(const Point& x, double angle_deg, double mu, const model::LawParams& p) {
  model::Scene s = scene(x);
  s.angle_deg = angle_deg;
  s.tangential.mu = mu;
  s.tangential.k_t = p.k1;
  s.tangential.gamma_t = p.gamma_n;  // tangential_damping on
  const double r = x.g.pair.r_eff, m = x.g.pair.m_eff;
  s.tangential.lever_i = r / (0.4 * m * r * r);  // sphere on a wall, I = 2/5 m R² (eq. 12)
  s.tangential.m_t = 1.0 / (1.0 / m + s.tangential.lever_i * r);
  return s;
}

std::vector<Point> grid() {  // every 7th point of kp × kc × φf × v0 × e × f0
  std::vector<Point> out;
  int i = 0;
  for (double kp : {1.1, 5.0, 1e3})
    for (double kc : {0.0, 0.5, 10.0})
      for (double phi : {1e-3, 0.05, 1.0})
        for (double v : {1e-5, 1e-2, 1.0, 30.0})
          for (double e : {0.3, 1.0})
            for (bool f0 : {false, true}) {
              if (i++ % 7 != 0) continue;
              Point x;
              x.kp_ratio = kp, x.kc_ratio = kc, x.phi_f = phi, x.v0 = v, x.e = e, x.f0 = f0;
              out.push_back(x);
            }
  return out;
}

std::string describe(const Point& x) {
  char b[160];
  std::snprintf(b, sizeof b, "kp/k1 %g kc/k1 %g phi_f %g v0 %g e %g f0 %s", x.kp_ratio, x.kc_ratio, x.phi_f, x.v0, x.e,
                x.f0 ? "on" : "off");
  return b;
}

}  // namespace

TEST_CASE("energy ledger closes in every engine over the stress grid", "[energy][ledger]") {
  Worst w, verlet;
  for (const Point& x : grid()) {
    const model::LawParams p = law(x);
    for (const char* m : {"exact", "rk8pd"}) check_run(p, scene(x), m, describe(x), w);
    check_run(p, scene(x), "verlet", describe(x), verlet, !x.f0);
    if (!x.f0) check_run(p, oblique(x, 30.0, 0.3, p), "rk8pd", "oblique 30 deg mu 0.3 " + describe(x), w);
  }
  w.report("grid (exact, rk8pd, oblique rk8pd)");
  verlet.report("grid (verlet)");
}

TEST_CASE("energy ledger closes at the extremes io/limits accepts", "[energy][ledger][extreme]") {
  Worst w, verlet;
  auto all = [&](Point x, const std::string& what) {
    const model::LawParams p = law(x);
    for (const char* m : {"exact", "rk8pd"}) check_run(p, scene(x), m, what, w);
    check_run(p, scene(x), "verlet", what, verlet);
  };
  Point slow;  // impact energy m* v²/2 ≈ 4e-287 J, just inside the window [1e-292, 4e292]
  slow.v0 = 1e-140, slow.kc_ratio = 0.5;
  all(slow, "v0 1e-140");
  Point fast;  // the velocity limit, 1e6 m/s
  fast.v0 = 1e6, fast.kc_ratio = 0.5;
  all(fast, "v0 1e6");
  Point damped;  // damping ratio 1e7, below the limit 1/sqrt(eps) = 6.7e7 (Verlet then refused by io)
  damped.kc_ratio = 0.5;
  model::LawParams p = law(damped);
  p.gamma_n = 1e7 * 2.0 * std::sqrt(damped.g.pair.m_eff * p.k1);
  for (const char* m : {"exact", "rk8pd"}) check_run(p, scene(damped), m, "zeta 1e7", w);
  Point well;  // pull-off ratio kappa = |f0| / (v sqrt(m* k1)) = 1e3, inside the limit 1e4
  well.f0 = true;
  p = law(well);
  well.v0 = std::fabs(p.f0) / (1e3 * std::sqrt(well.g.pair.m_eff * p.k1));
  for (const char* m : {"exact", "rk8pd"}) check_run(p, scene(well), m, "kappa 1e3", w);
  Point obl;  // oblique at the slow end of the window
  obl.v0 = 1e-140, obl.e = 0.5;
  p = law(obl);
  check_run(p, oblique(obl, 30.0, 0.3, p), "rk8pd", "oblique v0 1e-140", w);
  w.report("extremes");
  verlet.report("extremes (verlet)");
}
