// The fit's "never separates" early exit (src/fit/dem_trap.hpp, docs/fit.md "dt-aware fit"):
// on seeded random setups of every code — many of them sticking — the phase summary with the
// early exit is the full replay's, bit for bit, and the exit fires (the speed it exists for).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "dem/law.hpp"
#include "fit/dem_trap.hpp"
#include "model/time_step.hpp"

using namespace luding;

TEST_CASE("dem trap: the early exit gives the full replay's phase summary on every code", "[fit][dem]") {
  const double r = 0.001, mass = 4.0 * M_PI / 3.0 * r * r * r * 2500.0;
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto logu = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  int stuck = 0, exits = 0, total = 0;
  for (int c = 0; c < 7; ++c)
    for (int k = 0; k < 60; ++k) {
      model::LawParams p;
      p.k1 = logu(300, 3e4);
      p.kp = p.k1 * logu(1.5, 8);
      p.kc = p.k1 * logu(0.05, 2);
      p.phi_f = logu(0.02, 0.3);
      p.a12 = r;
      const double e = 0.6 + 0.35 * u(rng), le = std::log(e);
      p.gamma_n = 2.0 * std::sqrt(0.5 * mass * p.k1) * std::fabs(le) / std::sqrt(M_PI * M_PI + le * le);
      dem::Params d;
      d.code = static_cast<dem::Code>(c);
      d.a12 = r;
      if (dem::has_f0(d.code)) p.f0 = -logu(1e-5, 1e-3);
      dem::ReplaySetup s;
      s.law = dem::with_law(d, p);
      s.m1 = s.m2 = mass;
      s.r1 = s.r2 = r;
      s.x1 = -r;
      s.v0 = logu(1e-3, 0.3);
      s.dt = model::fixed_step(0.0, 20.0 + 40.0 * u(rng), 0.5 * mass, p.kp);
      const dem::PhaseSummary full = dem::replay_phases(s, 4), quick = fit::replay_phases_until_trapped(s, 4);
      INFO("code " << dem::code_name(d.code) << " k1 " << p.k1 << " kp " << p.kp << " kc " << p.kc << " v0 " << s.v0);
      CHECK(quick.mean == full.mean);
      CHECK(quick.min == full.min);
      CHECK(quick.max == full.max);
      CHECK(quick.stuck == full.stuck);
      CHECK(quick.first.max_overlap == full.first.max_overlap);
      stuck += full.stuck;
      exits += full.stuck > 0 && quick.first.steps < full.first.steps;
      ++total;
    }
  INFO(stuck << " stuck phases, " << exits << " of " << total << " setups left early");
  CHECK(stuck > 40);  // the sample exercises capture
  CHECK(exits > 10);  // and the exit fires
}
