#include "dem.hpp"
#include "fit_problem.hpp"

#include "fit/targets.hpp"
#include "io/dem_fit.hpp"
#include "io/friction_problem.hpp"

namespace luding::io {

namespace {
// The bodies and the free.k1 Hertz settings (docs/fit.md "Bounds").
void set_material(const Target& t, fit::Problem& p) {
  p.material.r_eff = t.c.pair.r_eff;
  p.material.y_eff = t.y_eff;
  p.material.hertz_velocity = t.characteristic_velocity;
  for (const auto& f : t.free)
    if (f.param == fit::Param::k1)
      p.material.k1_hertz_factor = f.hertz_factor, p.material.k1_hertz_prior = f.hertz_prior;
}
}  // namespace

fit::Problem build_problem(const Target& t) {
  fit::Problem p;
  p.base = t.c.law;
  for (const auto& f : t.free) {
    fit::FreeParameter q;
    q.param = f.param;
    q.lo = f.lo;
    q.hi = f.hi;
    q.start = f.start;
    q.scale = f.scale;
    p.free.push_back(q);
  }
  const model::Pair& pair = t.c.pair;
  for (std::size_t i = 0; i < t.restitution.size(); ++i) {
    const auto& d = t.restitution[i];
    const int index = d.index >= 0 ? d.index : int(i);  // its place among oblique entries too
    p.residuals.push_back(
        std::make_shared<fit::RestitutionTarget>(index, d.velocity, d.value, d.sigma, pair, continuum(t.c.solver)));
  }
  for (std::size_t i = 0; i < t.pull_off.size(); ++i) {
    const auto& d = t.pull_off[i];
    engine::Preload load;
    load.force = d.preload_force;
    load.overlap = d.preload_overlap;
    p.residuals.push_back(std::make_shared<fit::PullOffTarget>(int(i), load, d.value, d.sigma));
  }
  for (std::size_t i = 0; i < t.contact_time.size(); ++i) {
    const auto& d = t.contact_time[i];
    p.residuals.push_back(
        std::make_shared<fit::ContactTimeTarget>(int(i), d.velocity, d.value, d.sigma, pair, continuum(t.c.solver)));
  }
  std::vector<fit::Param> fitted;
  for (const auto& f : p.free) fitted.push_back(f.param);
  p.derive = fit::derive_fixed({t.kp_ratio, t.kc_ratio, t.restitution_coefficient}, pair, fitted);
  p.m_eff = pair.m_eff;
  set_material(t, p);
  use_dem_forward_model(t, p);  // case.dem: the replay at the user's dt (docs/fit.md "dt-aware fit")
  add_oblique_residuals(t, p);  // friction calibration (io/friction_problem.cpp)
  return p;
}

fit::FitOptions fit_options(const OptimizerSettings& s) {
  fit::FitOptions o;
  o.optimizer.algorithm = s.algorithm;
  o.optimizer.max_evaluations = s.max_evaluations;
  o.optimizer.max_seconds = s.max_seconds;
  o.optimizer.seed = s.seed;
  if (s.starts) o.optimizer.starts = *s.starts;
  if (s.global_fraction) o.optimizer.global_fraction = *s.global_fraction;
  return o;
}

}  // namespace luding::io
