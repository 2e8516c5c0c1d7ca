// Replay results → JSON (docs/cli.md "dem"): the replay's CollisionResult (engine method
// dem:<code>) as every collision is written, the `dem` block, the case's own method without dem
// as `continuum`, and the difference.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "csv_row.hpp"
#include "dem.hpp"
#include "echo.hpp"
#include "engine/replay.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "model/time_step.hpp"
#include "output.hpp"
#include "result_stream.hpp"
#include "results.hpp"

namespace luding::io {

json dem_block(const Case& c, const model::CollisionResult& r) {
  const double dt = dem_dt(c);  // the step engine::dem_setup takes
  const double tc = model::contact_period(c.pair.m_eff, c.law.kp);
  json d{{"code", dem::code_name(c.dem.code)},
         {"dt", dt},
         {"steps", r.solver.steps},
         {"steps_per_period", tc / dt},
         {"start_gap", c.dem.start_gap},
         {"phase", c.dem.average ? "average" : "given"},
         {"restitution_min", r.phases.min},
         {"restitution_max", r.phases.max},
         {"integrator", dem::velocity_verlet(c.dem.code) ? "velocity_verlet" : "leapfrog"},
         {"unbalanced_energy", engine::dem_unbalanced_energy(r)}};
  if (c.dem.average) {
    d["phases"] = c.dem.phases;
    d["phases_stuck"] = r.phases.stuck;
  }
  if (dem::traits(c.dem.code).reset_input)
    d["adhesive_reset"] = c.dem.reset == model::AdhesiveReset::consistent ? "consistent" : "fixed_k2";
  if (dem::has_limit_force(c.dem.code)) d["limit_force"] = c.dem.limit_force;
  return d;
}

json dem_point_json(const Case& c, const model::CollisionResult& r, double v) {
  json j = collision_json(r, false);
  j["dem"] = dem_block(c, r);
  j["velocity"] = v;
  return j;
}

void append_dem_sweep_csv(std::string& out, double v, const model::CollisionResult& r, bool oblique) {
  CsvRow row(out);
  row << v << r.restitution << (r.stuck ? "1" : "0") << r.contact_time << r.max_overlap << r.max_force
      << r.exit_velocity << r.phases.min << r.phases.max;
  if (oblique) {  // as append_sweep_csv: undefined only for a pair that sticks (an empty cell)
    for (const CsvCell& c : kTangentialSweepCsvCells) {
      const double x = c.get(r);
      if (std::isfinite(x))
        row << x;
      else if (r.stuck)
        row << "";
      else
        throw NonFiniteNumber(c.name);
    }
  }
  row.end();
}

namespace {

// A start gap within round-off of k whole steps v0 dt puts the first contact on a step where the
// codes' position round-off decides (docs/dialects.md): both outcomes, k and k + 1 steps.
void whole_step_note(const Case& c, json& j) {
  const std::string note = whole_step_note(c, c.law, c.scene.approach_speed);
  if (!note.empty()) j["notes"].push_back(note);
}
}  // namespace

std::string whole_step_note(const Case& c, const model::LawParams& law, double v) {
  if (!c.solver.dem.on) return "";
  model::Scene sc = c.scene;
  sc.approach_speed = v;
  const double dt = engine::dem_setup(law, sc, c.solver.dem).dt, g = c.dem.start_gap;
  const double k = std::round(g / (v * dt));
  if (!(k >= 1.0) || std::fabs(g - k * v * dt) > 64.0 * 2.2e-16 * g) return "";
  double e[2];
  for (int i = 0; i < 2; ++i) {
    engine::SolverConfig si = c.solver;
    si.dem.setup.start_gap = (k + (i ? 1e-6 : -1e-6)) * v * dt;  // just before / after the step
    e[i] = engine::collide(law, sc, si).restitution;
  }
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "dem.start_gap = %g m is %.0f whole steps v0 dt at v0 = %g m/s to round-off: the first contact falls "
                "on a step where the code's position round-off decides; e = %.9g if the contact is detected on step "
                "%.0f, %.9g on step %.0f (docs/dialects.md)",
                g, k, v, e[0], k, e[1], k + 1);
  return buf;
}

json dem_collision_json(const Case& c) {
  check_dem(c);
  const model::CollisionResult r = engine::collide(c.law, c.scene, c.solver);  // dem:<code>
  json j = collision_json(r, true);
  j["dem"] = dem_block(c, r);
  const model::CollisionResult cont = engine::collide(c.law, c.scene, continuum(c.solver));
  j["continuum"] = collision_json(cont, false);
  j["difference"] = {{"restitution", r.restitution - cont.restitution}};
  return j;
}

json dem_collide_result(const Case& c) {
  if (c.solver.record_trajectory)
    throw std::invalid_argument(
        "collide with dem: --csv and --plot are not available (the replay records no trajectory)");
  json j = result_header("collide", c);
  j.update(dem_collision_json(c));
  whole_step_note(c, j);
  return j;
}

std::string dem_sweep_text(const Case& c, bool csv, bool plot) {
  if (plot) throw std::invalid_argument("sweep with dem: --plot is not available");
  std::string text;
  Output memory = Output::in_memory(text);
  engine::SweepOptions so;
  check_dem(c);
  stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so, &c}, result_header("sweep", c), csv, memory);
  memory.commit();
  return text;
}

json dem_curve_head(const Case& c) {
  return {{"dem", {{"code", dem::code_name(c.dem.code)}, {"path_step", c.dem.path_step}}}};
}

long dem_curve_calls(const Case& c) {
  if (!(c.dem.path_step > 0.0)) throw InputError("dem.path_step", "missing (curve with dem needs the step length [m])");
  const double calls = engine::dem_curve_calls(c.path, c.dem.path_step);
  if (calls > engine::kMaxDemCurveCalls)
    throw InputError("dem.path_step", "too small: more than 1e7 routine calls along the path");
  return static_cast<long>(calls);
}

}  // namespace luding::io
