#include "dem_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem.hpp"
#include "dem/law.hpp"
#include "engine/collide.hpp"
#include "engine/replay.hpp"
#include "engine/pull_off.hpp"
#include "error.hpp"
#include "warning_merge.hpp"
#include "fit/dem_targets.hpp"
#include "model/time_step.hpp"

namespace luding::io {

namespace {
constexpr double kMinStepsPerContact = 10.0;  // below: e depends visibly on the step phase

fit::DemForward forward_of(const Case& c) {
  fit::DemForward f;
  f.setup = replay_setup(c, 1.0);  // v0 per datum; law per evaluation
  f.phases = c.dem.average ? c.dem.phases : 1;
  f.steps_per_period = c.dem.dt > 0.0 ? NAN : c.dem.steps_per_period;
  return f;
}

engine::Preload preload_of(const PullOffDatum& d) {
  engine::Preload load;
  load.force = d.preload_force;
  load.overlap = d.preload_overlap;
  return load;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

struct Collected {
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> warnings;
  double max_bias_sigma = 0.0, max_bias = 0.0;
};

void restitution_rows(const Target& t, const fit::FitResult& r, const fit::DemForward& f, Collected& out) {
  model::Scene scene;
  scene.pair = t.c.pair;
  engine::SolverConfig solver = continuum(t.c.solver);  // the continuum: the case without dem
  solver.record_trajectory = false;
  const std::string code = dem::code_name(t.c.dem.code);
  for (const auto& d : t.restitution) {
    const dem::ReplaySetup s = fit::dem_setup(f, r.law, d.velocity);
    const dem::PhaseSummary ps = engine::replay_phases(s, f.phases);
    scene.approach_speed = d.velocity;
    const model::CollisionResult cont = engine::collide(r.law, scene, solver);
    // The replay sums dt once per step with an active contact: the count is an integer (the sum's
    // round-off made it 72.99999999999994).
    const double steps = ps.first.stuck ? NAN : std::round(ps.first.contact_time / s.dt);
    const double bias = ps.mean - cont.restitution;
    out.rows.push_back({{"velocity", d.velocity},
                        {"measured", d.value},
                        {"sigma", d.sigma},
                        {"replay", ps.mean},
                        {"replay_min", ps.min},
                        {"replay_max", ps.max},
                        {"phases_stuck", ps.stuck},
                        {"continuum", cont.restitution},
                        {"continuum_stuck", cont.stuck},
                        {"dt_bias", bias},
                        {"steps_per_contact", std::isnan(steps) ? nlohmann::json() : nlohmann::json(std::lround(steps))}});
    if (std::fabs(bias) / d.sigma > out.max_bias_sigma) out.max_bias_sigma = std::fabs(bias) / d.sigma;
    out.max_bias = std::max(out.max_bias, std::fabs(bias));
    if (steps < kMinStepsPerContact)
      out.warnings.push_back(code + fmt(" at this dt: %.3g steps per contact at v = %g m/s (fewer than 10): dt is too "
                                        "coarse for these data; e depends on the step phase",
                                        steps, d.velocity));
    if ((ps.stuck > 0 && ps.stuck < f.phases) || (ps.stuck == f.phases) != cont.stuck)
      out.warnings.push_back(
          code +
          fmt(" at v = %g m/s: %g of %g start phases stick, the continuum law ", d.velocity, ps.stuck, f.phases) +
          (cont.stuck ? "sticks" : "does not") + ": the sticking threshold moves with dt here");
    if (ps.max - ps.min > d.sigma)
      out.warnings.push_back(code +
                             fmt(" at v = %g m/s: e spreads by %.3g over the start phases, more than sigma = %.3g",
                                 d.velocity, ps.max - ps.min, d.sigma));
  }
}

nlohmann::json pull_off_rows(const Target& t, const fit::FitResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  const dem::Params code = dem::with_law(dem_params(t.c), r.law);
  for (const auto& d : t.pull_off) {
    const double replay = fit::dem_pull_off(code, preload_of(d)), law = engine::pull_off(r.law, preload_of(d));
    rows.push_back({{"measured", d.value}, {"routine", replay}, {"continuum", law}, {"difference", replay - law}});
  }
  return rows;
}
}  // namespace

fit::DemForward dem_forward(const Case& c) { return forward_of(c); }

void use_dem_forward_model(const Target& t, fit::Problem& p) {
  if (!t.c.dem.on) return;
  check_dem(t.c);
  if (!t.contact_time.empty())
    throw InputError("targets.contact_time",
                     "not fitted through a DEM replay (case.dem): remove case.dem or the "
                     "contact_time data");
  for (const auto& f : t.free)
    if (f.param == fit::Param::f0 && !dem::has_f0(t.c.dem.code))
      throw InputError("free.f0", std::string(dem::code_name(t.c.dem.code)) + " has no pull-off force f0");
  const fit::DemForward f = forward_of(t.c);
  p.f0_available = dem::has_f0(t.c.dem.code);
  p.replay_work.dt = f.steps_per_period > 0.0 ? NAN : f.setup.dt;
  p.replay_work.steps_per_period = f.steps_per_period;
  p.replay_work.m_eff = dem::effective_mass(f.setup);
  p.threads = 0;  // a replay datum costs ~75 µs (16 phases): the residuals on every core (engine/pool.hpp)
  p.continuum = std::move(p.residuals);  // the continuum law: the global search (fit/multifidelity.hpp)
  p.residuals.clear();
  for (std::size_t i = 0; i < t.restitution.size(); ++i) {
    const auto& d = t.restitution[i];
    p.residuals.push_back(std::make_shared<fit::DemRestitutionTarget>(int(i), d.velocity, d.value, d.sigma, f));
  }
  const dem::Params code = dem_params(t.c);
  for (std::size_t i = 0; i < t.pull_off.size(); ++i) {
    const auto& d = t.pull_off[i];
    p.residuals.push_back(std::make_shared<fit::DemPullOffTarget>(int(i), preload_of(d), d.value, d.sigma, code));
  }
}

std::vector<std::string> add_dem_fit(const Target& t, const fit::FitResult& r, nlohmann::json& j) {
  if (!t.c.dem.on) return {};
  const fit::DemForward f = forward_of(t.c);
  Collected c;
  restitution_rows(t, r, f, c);
  for (const auto& d : t.restitution)  // issue 19: a start gap of whole steps (docs/cli.md "dem")
    if (const std::string n = whole_step_note(t.c, r.law, d.velocity); !n.empty()) c.warnings.push_back(n);
  const double dt = fit::dem_setup(f, r.law, 1.0).dt;
  const std::string code = dem::code_name(t.c.dem.code);
  if (c.max_bias_sigma > 1.0)
    c.warnings.push_back("the fitted parameters hold for " + code +
                         fmt(" at dt = %.4g s: the continuum law with "
                             "them gives e different by up to %.3g (%.3g sigma)",
                             dt, c.max_bias, c.max_bias_sigma));
  j["dem"] = {{"code", code},
              {"dt", dt},
              {"steps_per_period", model::contact_period(t.c.pair.m_eff, r.law.kp) / dt},
              {"phase", t.c.dem.average ? "average" : "given"},
              {"phases", f.phases},
              {"restitution", c.rows},
              {"pull_off", pull_off_rows(t, r)},
              {"pull_off_model", "routine"}};
  c.warnings = merge_warnings(c.warnings);  // one line per kind, listing the velocities (docs/fit.md)
  for (const auto& w : c.warnings) j["warnings"].push_back(w);
  return c.warnings;
}

}  // namespace luding::io
