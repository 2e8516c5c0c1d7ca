#pragma once
// The dt-aware forward model (docs/fit.md "dt-aware fit"): a TARGET whose case has `dem`
// predicts restitution by the code's fixed-step replay at the user's dt (averaged over start
// phases) and pull-off by the code's force routine along a quasi-static path.
#include <string>

#include "dem/replay.hpp"
#include "engine/pull_off.hpp"
#include "fit/problem.hpp"

namespace luding::fit {

// The replay of one collision target: the code, the bodies and the time step. The law
// parameters of `setup.law` other than those of LawParams (code, a12 as the code forms it,
// reset, limitForce) are kept; k1, kp, kc, φf, γn, f0, δc follow the fitted LawParams
// (dem::with_law).
struct DemForward {
  dem::ReplaySetup setup;
  int phases = 1;                 // 1: `phase: given`
  double steps_per_period = NAN;  // set: dt = π √(m*/kp)/N follows the fitted kp; NaN: dt fixed
};

// setup.law with the law parameters of p; dt resolved (DemForward::steps_per_period).
dem::ReplaySetup dem_setup(const DemForward& f, const model::LawParams& p, double velocity);

// Phase-averaged replay restitution at the datum's velocity (0 for a phase that sticks).
class DemRestitutionTarget : public Residual {
 public:
  DemRestitutionTarget(int index, double velocity, double value, double sigma, DemForward forward);
  double model(const model::LawParams& p) const override { return summary(p).mean; }
  std::string method(const model::LawParams&) const override;
  std::pair<double, double> attainable() const override { return {0.0, 1.0}; }
  double peak_overlap(const model::LawParams& p) const override { return summary(p).first.max_overlap; }
  // One replay of ~50 steps is ~5 µs (dem_bench at t_c/50, docs/dialects.md), once per phase.
  double nominal_seconds() const override { return 5e-6 * forward_.phases; }
  dem::PhaseSummary summary(const model::LawParams& p) const;
  const DemForward& forward() const { return forward_; }

 private:
  DemForward forward_;
};

// Load to the preload and unload through the code's routine at δ' = 0 (no dashpot): the most
// negative force. `path_steps` routine calls each way, then the minimum is refined by golden
// section between its neighbours on the history held before it (exact to round-off: the force
// there is max(unloading line, −kc δ) + f0, V-shaped).
double dem_pull_off(const dem::Params& law, const engine::Preload& preload, int path_steps = 400);

class DemPullOffTarget : public Residual {
 public:
  DemPullOffTarget(int index, engine::Preload preload, double value, double sigma, dem::Params law);
  double model(const model::LawParams& p) const override;
  std::string method(const model::LawParams&) const override;
  std::pair<double, double> attainable() const override;
  double nominal_seconds() const override { return 4e-5; }  // 2 × 400 routine calls + refinement

 private:
  engine::Preload preload_;
  dem::Params law_;
};

}  // namespace luding::fit
