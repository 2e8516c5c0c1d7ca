// The time step of an export (docs/dialects.md "Time step"): the dt the fit assumed, the refusal
// of another dt without --dt, and the replayed shift in e when the export's step or code differs.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dem.hpp"
#include "engine/replay.hpp"
#include "dem/exports.hpp"
#include "engine/collide.hpp"
#include "error.hpp"
#include "export.hpp"
#include "json_read.hpp"
#include "model/time_step.hpp"

namespace luding::io {

namespace {
bool is_fit(const json& j) {
  return j.is_object() && j.contains("ludingcal") && j.at("ludingcal").is_object() &&
         j.at("ludingcal").value("command", "") == "fit";
}

// The fit's head-on restitution data, from its residuals (one per datum, in the TARGET's order).
void fit_data(const json& j, ExportSource& s) {
  if (!j.contains("residuals") || !j.at("residuals").is_array()) return;
  for (const json& r : j.at("residuals"))
    if (r.is_object() && r.value("target", "") == "restitution" && r.contains("velocity") &&
        r.at("velocity").is_number()) {
      s.velocities.push_back(r.at("velocity").get<double>());
      s.measured.push_back(r.contains("measured") && r.at("measured").is_number() ? r.at("measured").get<double>()
                                                                                   : NAN);
    }
}

std::string fmt(const char* f, double x) {
  char b[48];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

int phases_of(const Case& c) { return c.dem.on && c.dem.average ? c.dem.phases : 16; }

// e at v as the source assumed it: its dem replay (mean over its phases) or the continuum law.
double assumed_e(const Case& c, double v) {
  if (c.dem.on) return engine::replay_phases(replay_setup(c, v), c.dem.average ? c.dem.phases : 1).mean;
  model::Scene scene = c.scene;
  scene.approach_speed = v;
  return engine::collide(c.law, scene, c.solver).restitution;
}

// The same case replayed by `code` at dt, averaged over the source's phases (16 for the continuum).
Case at_step(const Case& c, dem::Code code, double dt) {
  Case d = c;
  d.dem.on = true;
  d.dem.code = code;
  d.dem.dt = dt;
  d.dem.steps_per_period = 0.0;
  d.dem.average = true;
  d.dem.phases = phases_of(c);
  return d;
}

std::vector<std::string> shift_lines(const ExportSource& s, const std::string& target, double dt) {
  const auto& names = dem::code_names();
  const auto it = std::find(names.begin(), names.end(), target);
  if (it == names.end()) return {"e at dt = " + fmt("%.6g", dt) + " s is not replayed for " + target + "."};
  const Case d = at_step(s.c, static_cast<dem::Code>(it - names.begin()), dt);
  std::vector<std::string> out{"shift in e at dt = " + fmt("%.6g", dt) + " s (" + target + " replay, mean of " +
                               std::to_string(d.dem.phases) + " start phases) against the " +
                               (s.c.dem.on ? std::string(dem::code_name(s.c.dem.code)) + " replay at " +
                                                 fmt("%.6g", dem_dt(s.c)) + " s"
                                           : std::string("continuum law")) +
                               ":"};
  try {
    check_dem(d);
    for (double v : s.velocities) {
      const double a = assumed_e(s.c, v), b = engine::replay_phases(replay_setup(d, v), d.dem.phases).mean;
      out.push_back("  v = " + fmt("%.6g", v) + " m/s: e " + fmt("%.6f", a) + " -> " + fmt("%.6f", b) + " (" +
                    fmt("%+.3e", b - a) + ")");
    }
  } catch (const std::exception& e) {
    out.push_back("  not replayed: " + std::string(e.what()));
  }
  return out;
}
}  // namespace

ExportSource export_source_of(const json& j, const std::string& origin) {
  ExportSource s;
  s.fit = is_fit(j);
  s.c = export_source(j, origin);
  if (s.fit) {
    fit_data(j, s);
  } else if (j.is_object() && j.contains("impact")) {
    s.velocities = {s.c.scene.approach_speed};
    s.measured = {NAN};
  }
  return s;
}

ExportSource read_export_source(const std::string& file) {
  const json j = read_json_file(file);
  try {
    return export_source_of(j, file);
  } catch (const InputError& e) {
    throw InputError(e.path(), e.message() + " (in " + file + ")");
  }
}

double export_step(const ExportSource& s, std::optional<double> dt) {
  const double limit = 2.0 * std::sqrt(s.c.pair.m_eff / s.c.law.kp);
  if (dt) {
    if (!(*dt > 0.0) || !std::isfinite(*dt)) throw InputError("--dt", "must be a step > 0 [s], got " + fmt("%g", *dt));
    if (!(*dt < limit))
      throw InputError("--dt", fmt("%g", *dt) + " s is at or above the stability limit 2 sqrt(m*/kp) = " +
                                   fmt("%g", limit) + " s of every code's integrator");
    return *dt;
  }
  // A continuum fit assumed dt -> 0: the export takes t_c/50 (the step `fit --export` takes), and
  // export_at states the replayed shift in e at that step (docs/dialects.md "Time step").
  if (s.fit && !s.c.dem.on) return model::fixed_step(0.0, kContinuumStepsPerPeriod, s.c.pair.m_eff, s.c.law.kp);
  return s.c.dem.on ? dem_dt(s.c) : 0.0;
}

std::string export_at(const ExportSource& s, const std::string& target, std::optional<double> dt,
                      std::vector<std::string>* shift) {
  const double step = export_step(s, dt);
  dem::ExportInput in = export_input(s.c, target);
  in.dt = step;
  if (s.fit) {
    in.assumed = s.c.dem.on ? dem::ExportInput::Assumed::replay : dem::ExportInput::Assumed::continuum;
    in.assumed_dt = s.c.dem.on ? dem_dt(s.c) : 0.0;
    in.assumed_code = s.c.dem.on ? dem::code_name(s.c.dem.code) : "";
  }
  const bool same = s.c.dem.on && step == dem_dt(s.c) && target == dem::code_name(s.c.dem.code);
  if (!same && (dt || s.fit) && !s.velocities.empty()) in.notes = shift_lines(s, target, step);
  if (shift) *shift = in.notes;
  return dem::export_text(in);
}

}  // namespace luding::io
