// Replay results → JSON (docs/cli.md "dem"): the collide fields from the replay, the `dem`
// block, the exact solver's answer as `continuum`, and the difference.
#include <cmath>
#include <stdexcept>

#include "csv_row.hpp"
#include "dem.hpp"
#include "echo.hpp"
#include "engine/collide.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "model/time_step.hpp"
#include "results.hpp"

namespace luding::io {

namespace {
json replay_fields(const dem::PhaseSummary& ps, const dem::ReplaySetup& s) {
  const dem::ReplayResult& r = ps.first;
  const double m = dem::effective_mass(s);
  const double e = ps.mean;
  return {{"restitution", e},
          {"stuck", r.stuck},
          {"contact_time", r.stuck ? json() : json(r.contact_time)},
          {"max_overlap", r.max_overlap},
          {"max_force", r.max_force},
          {"residual_overlap", r.residual_overlap},  // δ0 of the code's line at separation (replay.hpp)
          {"exit_velocity", e * s.v0},               // consistent with the (phase-averaged) restitution
          {"restitution_tangential", json()},        // head-on: undefined, null as in collide's head-on result
          {"energy", {{"impact", 0.5 * m * s.v0 * s.v0}, {"rebound", 0.5 * m * r.exit_velocity * r.exit_velocity}}},
          {"solver",
           {{"method", std::string("dem:") + dem::code_name(s.law.code)},
            {"steps", r.steps},
            {"rhs_evaluations", r.steps},
            {"events", 0}}}};
}

json dem_block(const Case& c, const dem::PhaseSummary& ps, const dem::ReplaySetup& s) {
  const double tc = model::contact_period(c.pair.m_eff, c.law.kp);
  json d{{"code", dem::code_name(c.dem.code)},
         {"dt", s.dt},
         {"steps", ps.first.steps},
         {"steps_per_period", tc / s.dt},
         {"start_gap", s.start_gap},
         {"phase", c.dem.average ? "average" : "given"},
         {"restitution_min", ps.min},
         {"restitution_max", ps.max},
         {"integrator", dem::velocity_verlet(c.dem.code) ? "velocity_verlet" : "leapfrog"}};
  if (c.dem.average) {
    d["phases"] = c.dem.phases;
    d["phases_stuck"] = ps.stuck;
  }
  if (c.dem.code == dem::Code::aspherix)
    d["adhesive_reset"] = c.dem.reset == dem::Reset::consistent ? "consistent" : "fixed_k2";
  if (c.dem.code == dem::Code::aspherix || c.dem.code == dem::Code::liggghts_luding)
    d["limit_force"] = c.dem.limit_force;
  return d;
}
}  // namespace

json dem_point_json(const Case& c, double v, dem::PhaseSummary* out) {
  const dem::ReplaySetup s = replay_setup(c, v);
  const dem::PhaseSummary ps = dem::replay_phases(s, c.dem.average ? c.dem.phases : 1);
  json j = replay_fields(ps, s);
  j["dem"] = dem_block(c, ps, s);
  if (out) *out = ps;
  return j;
}

json dem_collision_json(const Case& c) {
  check_dem(c);
  json j = dem_point_json(c, c.scene.approach_speed);
  const model::CollisionResult cont = engine::collide(c.law, c.scene, c.solver);
  j["continuum"] = collision_json(cont, false);
  j["difference"] = {{"restitution", j["restitution"].get<double>() - cont.restitution}};
  return j;
}

json dem_collide_result(const Case& c) {
  if (c.solver.record_trajectory)
    throw std::invalid_argument(
        "collide with dem: --csv and --plot are not available (the replay records no trajectory)");
  json j = result_header("collide", c);
  j.update(dem_collision_json(c));
  return j;
}

std::string dem_sweep_text(const Case& c, bool csv, bool plot) {
  check_dem(c);
  if (plot) throw std::invalid_argument("sweep with dem: --plot is not available");
  json j = result_header("sweep", c);
  j["points"] = json::array();
  std::string rows =
      "velocity,restitution,stuck,contact_time,max_overlap,max_force,exit_velocity,restitution_min,restitution_max\n";
  CsvRow row(rows);
  for (double v : c.sweep_velocities) {
    dem::PhaseSummary ps;
    json p = dem_point_json(c, v, &ps);
    p["velocity"] = v;
    row << v << ps.mean << (ps.first.stuck ? "1" : "0") << (ps.first.stuck ? NAN : ps.first.contact_time)
        << ps.first.max_overlap << ps.first.max_force << ps.mean * v << ps.min << ps.max;
    row.end();
    j["points"].push_back(p);
  }
  return csv ? rows : result_text(j);
}

json dem_curve_json(const Case& c) {
  check_dem(c);
  if (!(c.dem.path_step > 0.0)) throw InputError("dem.path_step", "missing (curve with dem needs the step length [m])");
  const dem::Params p = dem_params(c);
  dem::State st;
  json pts = json::array();
  constexpr double kMaxCalls = 1e7;
  double calls = 0.0;
  for (std::size_t i = 0; i + 1 < c.path.size(); ++i) {
    const double a = c.path[i], b = c.path[i + 1];
    const double n = std::max(1.0, std::round(std::fabs(b - a) / c.dem.path_step));
    calls += n;
    if (calls > kMaxCalls) throw InputError("dem.path_step", "too small: more than 1e7 routine calls along the path");
    for (long k = 1; k <= long(n); ++k) {
      const double delta = a + (b - a) * (double(k) / n);
      const dem::Force f = dem::contact_force(p, st, delta, 0.0);  // quasi-static: δ' = 0
      st = f.next;
      pts.push_back({{"overlap", delta}, {"force", f.force}, {"delta_max", st.delta_max}});
    }
  }
  return {{"points", pts}, {"dem", {{"code", dem::code_name(c.dem.code)}, {"path_step", c.dem.path_step}}}};
}

}  // namespace luding::io
