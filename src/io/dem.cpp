#include "dem.hpp"

#include <algorithm>
#include <cmath>

#include "dem/law.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "model/damping.hpp"
#include "model/parameter_table.hpp"
#include "model/time_step.hpp"
#include "number_format.hpp"
#include "parameters.hpp"

namespace luding::io {

namespace {
// "contact." + the manual name of a row (model/parameter_table.hpp).
std::string contact_key(const model::ParameterRow& r) { return std::string("contact.") + r.name; }

dem::Code parse_code(const json& j, const std::string& path) {
  const std::string p = join_path(path, "code");
  if (!j.contains("code")) throw InputError(p, "missing (one of the DEM codes, e.g. \"liggghts-luding\")");
  if (!j.at("code").is_string()) throw InputError(p, "must be a string, got " + show(j.at("code")));
  const std::string name = j.at("code").get<std::string>();
  const auto& names = dem::code_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    const std::string hint = closest(name, names);
    throw InputError(p,
                     "unknown DEM code \"" + name + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
  }
  return static_cast<dem::Code>(it - names.begin());
}

void parse_step(const json& j, const std::string& path, DemSection& d) {
  const auto dt = optional_number(j, "dt", path);
  const auto n = optional_number(j, "steps_per_period", path);
  if (dt && n) throw InputError(join_path(path, "steps_per_period"), "given twice (also as dem.dt): give one");
  if (!dt && !n) throw InputError(join_path(path, "dt"), "missing (give dt [s] or steps_per_period)");
  if (dt) d.dt = check_bound(join_path(path, "dt"), {0, 1e3, true, false}, *dt);
  if (n) d.steps_per_period = check_bound(join_path(path, "steps_per_period"), {1, 1e8, false, false}, *n);
}

void parse_phase(const json& j, const std::string& path, DemSection& d) {
  d.average = optional_choice(j, "phase", path, {"given", "average"}).value_or("given") == "average";
  if (auto k = optional_number(j, "phases", path)) {
    if (!d.average)
      throw InputError(join_path(path, "phases"), "only with \"phase\": \"average\", got " + show(j.at("phases")));
    check_bound(join_path(path, "phases"), {1, 4096, false, false}, *k);
    if (*k != std::floor(*k))
      throw InputError(join_path(path, "phases"), "must be an integer, got " + show(j.at("phases")));
    d.phases = int(*k);
  }
}

void parse_code_options(const json& j, const std::string& path, DemSection& d) {
  if (j.contains("adhesive_reset")) {
    if (!dem::traits(d.code).reset_input)
      throw InputError(join_path(path, "adhesive_reset"), std::string("only for aspherix (") + dem::code_name(d.code) +
                                                              " has one reset rule, docs/dialects.md)");
    d.reset = *optional_choice(j, "adhesive_reset", path, {"consistent", "fixed_k2"}) == "consistent"
                  ? model::AdhesiveReset::consistent
                  : model::AdhesiveReset::fixed_k2;
  }
  if (j.contains("limit_force")) {
    if (!dem::has_limit_force(d.code))
      throw InputError(join_path(path, "limit_force"), std::string("only for liggghts-luding and aspherix (") +
                                                           dem::code_name(d.code) + " has no limitForce)");
    d.limit_force = *optional_switch(j, "limit_force", path);
  }
}

// The case's input object ("input" of Case::resolved), or null.
const json* case_input(const Case& c) {
  const auto it = c.resolved.find("input");
  return it != c.resolved.end() && it->is_object() ? &*it : nullptr;
}

// Oblique yade / woo replays (engine/replay_oblique_leapfrog.cpp): Yade shears with its one
// viscous coefficient G0 = γn (LudingPM.cpp, Law2_ScGeom_LudingPhys_Basic): a tangential damping
// other than γn is not Yade's.
void check_oblique_leapfrog(const Case& c) {
  if (c.dem.code == dem::Code::yade && c.scene.tangential.gamma_t != c.law.gamma_n)
    throw InputError("contact.tangential_damping",
                     "off, but Yade's LudingPM shears with its normal viscosity G0 = gamma_n = " +
                         number_text(c.law.gamma_n) + " (no separate tangential damping)");
}

// Yade's LudingPM law (Law2_ScGeom_LudingPhys_Basic, on ScGeom: no bending state) has no rolling
// resistance: a rolling friction for dem.code yade is refused with that reason.
void refuse_yade_rolling(const Case& c) {
  const json* input = case_input(c);
  if (!input || !input->contains("contact") || !input->at("contact").is_object()) return;
  const json& contact = input->at("contact");
  for (const char* key : {model::row("mu_r").name, model::row("mu_r").symbol}) {
    if (!contact.contains(key) || (contact.at(key).is_number() && contact.at(key).get<double>() == 0.0)) continue;
    throw InputError(std::string("contact.") + key,
                     "Yade's LudingPM (Law2_ScGeom_LudingPhys_Basic) has no rolling resistance; only 0 for yade, got " +
                         show(contact.at(key)));
  }
}
}  // namespace

DemSection parse_dem(const json& j, const std::string& path) {
  expect_object(j, path);
  reject_unknown_keys(
      j, path,
      {"code", "dt", "steps_per_period", "start_gap", "phase", "phases", "path_step", "adhesive_reset", "limit_force",
       "tangential", "rolling_friction", "krDivKn", "viscR"});
  DemSection d;
  d.on = true;
  d.code = parse_code(j, path);
  parse_step(j, path, d);
  if (auto g = optional_number(j, "start_gap", path))
    d.start_gap = check_bound(join_path(path, "start_gap"), {0, 1e3, false, false}, *g);
  parse_phase(j, path, d);
  if (auto s = optional_number(j, "path_step", path))
    d.path_step = check_bound(join_path(path, "path_step"), {0, 1e3, true, false}, *s);
  parse_code_options(j, path, d);
  return d;
}

void check_dem(const Case& c) {
  if (!c.dem.on) return;
  const std::string code = dem::code_name(c.dem.code);
  if (c.law.viscous.on)
    throw InputError(contact_key(model::row("mu_f")),
                     std::string("Legendre (viscous) damping is not replayed by dem; give ") + model::row("e").name);
  if (c.law.f0 != 0.0 && !dem::has_f0(c.dem.code))
    throw InputError(
        contact_key(model::row("f0")),
        code + " has no pull-off force f0 (got " + number_text(c.law.f0) + "); use liggghts-luding or aspherix");
  const bool leapfrog_oblique = c.dem.code == dem::Code::yade || c.dem.code == dem::Code::woo;
  // Oblique: the velocity-Verlet codes io/dem_oblique.cpp, the leapfrog codes check_oblique_leapfrog.
  if (c.scene.angle_deg != 0.0 && !dem::velocity_verlet(c.dem.code) && !leapfrog_oblique)
    throw InputError("impact.angle_deg", "dem replays are head-on only, got " + number_text(c.scene.angle_deg));
  if (c.scene.angle_deg != 0.0) check_oblique_leapfrog(c);
  if (c.dem.code == dem::Code::yade) refuse_yade_rolling(c);
  if (c.law.phi_f > dem::traits(c.dem.code).phi_f_max)
    throw InputError(contact_key(model::row("phi_f")),
                     "MercuryDPM setPlasticParameters needs phi_f <= 1, got " + number_text(c.law.phi_f));
}

void resolve_limit_force(Case& c, const json& conventions, const json& dem, const std::string& path) {
  if (!c.dem.on || !conventions.is_object() || !conventions.contains("limit_force")) return;
  const std::string conv_key = join_path(path, "conventions.limit_force");
  const bool clip = c.law.conv.limit_force;
  const std::string code = dem::code_name(c.dem.code);
  if (!dem::has_limit_force(c.dem.code)) {
    if (clip)
      throw InputError(conv_key, "true, but dem.code " + code +
                                     " has no limitForce: the replay cannot clip (remove one of the two keys)");
    return;
  }
  if (dem.contains("limit_force") && c.dem.limit_force != clip)
    throw InputError(join_path(path, "dem.limit_force"),
                     std::string(c.dem.limit_force ? "true" : "false") + " conflicts with conventions.limit_force: " +
                         (clip ? "true" : "false") + " (one physical switch: give it once)");
  c.dem.limit_force = clip;  // the one switch: the continuum's and the replay's
}

engine::DemConfig dem_config(const Case& c) {
  engine::DemConfig d;
  d.on = c.dem.on;
  if (!d.on) return d;
  d.setup = replay_setup(c, 0.0);  // v0 and dt per collision (engine::dem_setup)
  d.dt = c.dem.dt;
  d.steps_per_period = c.dem.steps_per_period;
  d.phases = c.dem.average ? c.dem.phases : 1;
  d.oblique = c.dem.oblique;
  return d;
}

engine::SolverConfig continuum(const engine::SolverConfig& s) {
  engine::SolverConfig out = s;
  out.dem = {};
  return out;
}

dem::Params dem_params(const Case& c) {
  dem::Params p;
  p.code = c.dem.code;
  p = dem::with_law(p, c.law);  // the law's values, f0 and δc only where the code has them
  p.conv.limit_force = c.dem.limit_force;
  p.conv.adhesive_reset = dem::traits(p.code).reset_input ? c.dem.reset : dem::traits(p.code).reset;
  const bool wall = c.bodies.size() == 2 && c.bodies[1].wall;
  const dem::WallRule rule = dem::traits(p.code).wall;
  p.a12 = c.law.a12;  // 2R*; against a wall as the code forms it (dem::WallReach)
  if (wall && rule.reach == dem::WallReach::zero) p.a12 = 0.0;
  if (wall && rule.reach == dem::WallReach::r) p.a12 = c.bodies[0].radius;
  p.touch_is_contact = wall && rule.touch_is_contact;  // LIGGGHTS 3.8.0 wall/gran, docs/dialects.md
  return p;
}

double dem_dt(const Case& c) { return model::fixed_step(c.dem.dt, c.dem.steps_per_period, c.pair.m_eff, c.law.kp); }

dem::ReplaySetup replay_setup(const Case& c, double v0) {
  dem::ReplaySetup s;
  s.law = dem_params(c);
  s.m1 = c.bodies[0].mass();
  s.r1 = c.bodies[0].radius;
  s.m2 = c.bodies[1].wall ? 0.0 : c.bodies[1].mass();
  s.r2 = c.bodies[1].wall ? 0.0 : c.bodies[1].radius;
  s.v0 = v0;
  s.start_gap = c.dem.start_gap;
  s.dt = dem_dt(c);
  return s;
}

namespace {
// e as the case (or the fit result, through export.cpp) gave it, bit for bit, while the law's γn
// is still the one eq. (10) made of it; else e of eq. (10) from γn (γn given, or a refitted k1).
// Issue 21: e = 0.1 came out as 0.09999999999999998 after the round trip through γn.
double export_restitution(const Case& c) {
  const auto& row = model::row("e");
  const json* contact = c.resolved.contains("input") && c.resolved.at("input").contains("contact")
                            ? &c.resolved.at("input").at("contact")
                            : nullptr;
  for (const char* key : {row.name, row.symbol}) {
    if (!contact || !contact->is_object() || !contact->contains(key) || !contact->at(key).is_number()) continue;
    const double e = contact->at(key).get<double>();
    const double gamma = e < 1.0 ? model::gamma_from_restitution(e, c.pair.m_eff, c.law.k1) : 0.0;
    if (gamma == c.law.gamma_n) return e;
  }
  return model::restitution_from_gamma(c.law.gamma_n, c.pair.m_eff, c.law.k1);
}
}  // namespace

dem::ExportInput export_input(const Case& c, const std::string& target) {
  dem::ExportInput in = dem::with_law(dem::ExportInput{}, c.law);  // f0 as given: the target says what it does
  in.target = target;
  in.restitution = export_restitution(c);
  in.mu = c.scene.tangential.mu;
  const json* input = case_input(c);
  if (input && input->contains("conventions") && input->at("conventions").is_object() &&
      input->at("conventions").contains("tangential_stiffness"))
    in.k_t = c.scene.tangential.k_t;  // given: the exports' ks / ktDivKn follow it (else 2/7 k1)
  in.density = c.bodies[0].density;
  in.radius = c.bodies[0].radius;
  in.wall = c.bodies[1].wall;
  in.radius_other = in.wall ? NAN : c.bodies[1].radius;
  in.m_eff = c.pair.m_eff;
  in.r_eff = c.pair.r_eff;
  if (c.dem.on) {
    in.dt = dem_dt(c);
    in.conv.limit_force = c.dem.limit_force;
    in.conv.adhesive_reset = c.dem.reset;
  }
  in.oblique = c.dem.oblique;  // tangential model, tan_luding ratios, MercuryDPM's k_t (every case)
  return in;
}

}  // namespace luding::io
