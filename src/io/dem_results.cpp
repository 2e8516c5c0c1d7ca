// Replay results → JSON (docs/cli.md "dem"): the collide fields from the replay, the `dem`
// block, the exact solver's answer as `continuum`, and the difference.
#include <cmath>

#include "dem.hpp"
#include "engine/collide.hpp"
#include "error.hpp"
#include "json_read.hpp"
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
          {"exit_velocity", e * s.v0},  // consistent with the (phase-averaged) restitution
          {"restitution_tangential", json()},  // head-on: undefined, null as in collide's head-on result
          {"energy", {{"impact", 0.5 * m * s.v0 * s.v0}, {"rebound", 0.5 * m * r.exit_velocity * r.exit_velocity}}},
          {"solver", {{"method", std::string("dem:") + dem::code_name(s.law.code)}, {"steps", r.steps},
                      {"rhs_evaluations", r.steps}, {"events", 0}}}};
}

json dem_block(const Case& c, const dem::PhaseSummary& ps, const dem::ReplaySetup& s) {
  const double tc = M_PI * std::sqrt(c.pair.m_eff / c.law.kp);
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
  if (c.dem.code == dem::Code::aspherix || c.dem.code == dem::Code::liggghts_luding) d["limit_force"] = c.dem.limit_force;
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

dem::ExportInput export_input(const Case& c, const std::string& target) {
  dem::ExportInput in;
  in.target = target;
  in.k1 = c.law.k1;
  in.kp = c.law.kp;
  in.kc = c.law.kc;
  in.phi_f = c.law.phi_f;
  in.f0 = c.law.f0;
  in.gamma_n = c.law.gamma_n;
  // e of eq. (10) for this pair (exact inverse when γ_n was given directly).
  const double z = c.law.gamma_n / (2.0 * std::sqrt(c.pair.m_eff * c.law.k1));
  in.restitution = z < 1.0 ? std::exp(-M_PI * z / std::sqrt(1.0 - z * z)) : 0.0;
  in.mu = c.scene.tangential.mu;
  in.density = c.bodies[0].density;
  in.radius = c.bodies[0].radius;
  in.wall = c.bodies[1].wall;
  in.m_eff = c.pair.m_eff;
  in.r_eff = c.pair.r_eff;
  if (c.dem.on) {
    in.dt = dem_dt(c);
    in.limit_force = c.dem.limit_force;
    in.reset = c.dem.reset;
  }
  return in;
}

}  // namespace luding::io
