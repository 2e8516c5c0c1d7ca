#include "dem_trap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace luding::fit {

bool never_separates(const dem::ReplaySetup& s, const dem::ReplayResult& r) {
  if (!r.stuck) return false;
  const dem::State& st = r.end.state;
  const double reach = s.r1 + (s.m2 == 0.0 ? 0.0 : s.r2);
  const double d = reach - (r.end.x2 - r.end.x1), rate = r.end.v1 - r.end.v2;
  if (!(d > 0.0) || !st.active) return false;
  // The line through the routine at rate 0 (no dashpot): slope k2 by a central difference, exact
  // for a straight line up to round-off (checked below at every probe point).
  const auto at = [&](double x) { return dem::contact_force(s.law, st, x, 0.0); };
  const double h = 1e-6 * d;
  const double f = at(d).force, k2 = (at(d + h).force - at(d - h).force) / (2.0 * h);
  if (!(k2 > 0.0)) return false;
  const double m = dem::effective_mass(s), w2 = k2 / m, shrink = 1.0 - 0.25 * w2 * s.dt * s.dt;
  if (!(shrink > 0.5)) return false;  // ω dt > √2: the discrete orbit is far from the oscillator's
  const double eq = d - f / k2;
  const double amp = 1.01 * std::sqrt((d - eq) * (d - eq) + rate * rate / (w2 * shrink)) + 1e-9 * d;
  if (!(eq - amp > 0.0)) return false;  // the orbit would reach δ = 0: it may separate
  for (int i = 0; i <= 8; ++i) {        // the routine stays on this line over [eq − amp, eq + amp]
    const double x = eq - amp + 2.0 * amp * i / 8.0;
    const dem::Force g = at(x);
    const double line = f + k2 * (x - d);
    if (g.branch != model::Branch::unloading || g.next.delta_max != st.delta_max ||
        std::fabs(g.force - line) > 1e-9 * (std::fabs(f) + std::fabs(k2) * amp))
      return false;
  }
  return true;
}

dem::ReplayResult replay_until_trapped(const dem::ReplaySetup& s, double short_periods) {
  // At short_periods, then at 4× that (a damped orbit through the adhesive branch settles onto
  // its line within a few periods), then the full replay: at most 1.25× its cost.
  for (double periods : {short_periods, 4.0 * short_periods}) {
    if (periods >= s.stuck_periods) break;
    dem::ReplaySetup quick = s;
    quick.stuck_periods = periods;
    const dem::ReplayResult r = dem::replay(quick);
    if (!r.stuck || never_separates(s, r)) return r;  // separated: the same steps as the full replay
  }
  return dem::replay(s);
}

dem::PhaseSummary replay_phases_until_trapped(const dem::ReplaySetup& s, int phases) {
  if (phases < 1) throw std::invalid_argument("dem replay: phases must be >= 1");
  dem::PhaseSummary sum;
  double total = 0.0;
  for (int k = 0; k < phases; ++k) {  // as dem::replay_phases
    dem::ReplaySetup sk = s;
    sk.start_gap = s.start_gap + (double(k) / phases) * s.v0 * s.dt;
    const dem::ReplayResult r = replay_until_trapped(sk);
    if (k == 0) {
      sum.first = r;
      sum.min = sum.max = r.restitution;
    }
    sum.min = std::min(sum.min, r.restitution);
    sum.max = std::max(sum.max, r.restitution);
    sum.stuck += r.stuck ? 1 : 0;
    total += r.restitution;
  }
  sum.mean = total / phases;
  return sum;
}

}  // namespace luding::fit
