#include "mechanism.hpp"

#include <algorithm>
#include <cmath>

#include "fit/text.hpp"

namespace luding::fit {

LossSplit loss_split(const model::LawParams& law, const model::Pair& pair, engine::SolverConfig solver, double v0) {
  model::Scene scene;
  scene.pair = pair;
  scene.approach_speed = v0;
  solver.record_trajectory = true;
  const model::CollisionResult c = engine::collide(law, scene, solver);
  LossSplit s;
  s.velocity = v0;
  s.restitution = c.restitution;
  s.impact = 0.5 * pair.m_eff * v0 * v0;
  s.lost = s.impact * (1.0 - c.restitution * c.restitution);
  s.dent = c.residual_overlap;
  s.plastic = c.energy.plastic;
  s.viscous = c.energy.viscous;
  s.f0 = law.f0;
  s.kc = law.kc;
  const auto& tr = c.trajectory;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const model::Sample &a = tr[i - 1], &b = tr[i];
    const double dt = b.t - a.t;
    if (!(dt > 0.0)) continue;
    if (a.branch == model::Branch::free && b.branch == model::Branch::free) {
      // eq. (7) on the dent: f_hys = 0, the dashpot γ δ' is the contact force (besides f0).
      s.dashpot_free += 0.5 * dt * law.gamma_n * (a.rate * a.rate + b.rate * b.rate);
      s.peak_pull = std::min({s.peak_pull, law.gamma_n * a.rate, law.gamma_n * b.rate});
    }
    // Attraction while separating (δ' < 0): f_hys + f0 = F − γ δ' in contact, F outside.
    auto pull = [&](const model::Sample& x) {
      const double attr = x.overlap > 0.0 ? x.force - law.gamma_n * x.rate : x.force;
      return x.rate < 0.0 ? std::max(0.0, -attr) * -x.rate : 0.0;
    };
    s.adhesion += 0.5 * dt * (pull(a) + pull(b));
  }
  return s;
}

std::string mechanism_warning(const LossSplit& s) {
  if (!(s.restitution > 0.0 && s.lost > 0.0)) return "";
  auto pc = [&](double w) { return num(100.0 * w / s.lost, 2) + " %"; };
  if (!(s.dashpot_free >= 0.05 * s.lost && s.dashpot_free > s.adhesion)) return "";
  return "mechanism: at the slowest impact (v = " + num(s.velocity) + " m/s, fitted e = " + num(s.restitution) +
         ") the dissipation at low speed comes from the dashpot pulling on the free branch, not from adhesion: "
         "while the bead leaves its " +
         num(s.dent * 1e9, 3) + " nm dent (branch free: no elastic force) the dashpot pulls with up to " +
         num(-s.peak_pull * 1e3, 3) + " mN and takes " + pc(s.dashpot_free) +
         " of the lost energy, adhesion (kc = " + num(s.kc) + " N/m, f0 = " + num(s.f0) + " N) " + pc(s.adhesion) +
         "; plastic work " + pc(s.plastic) + ", the dashpot elsewhere " + pc(s.viscous - s.dashpot_free) +
         ". This is the law's damping acting in the force-free dent (eq. 7), which the DEM codes share; if the "
         "low-speed drop of e is adhesion in the experiment, pull_off data at low preload or a free kc test it";
}

}  // namespace luding::fit
