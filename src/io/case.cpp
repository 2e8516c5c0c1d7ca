#include "case.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "contact.hpp"
#include "dem.hpp"
#include "engine/sweep.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "budget.hpp"
#include "limits.hpp"
#include "number_format.hpp"
#include "model/switching.hpp"
#include "parameters.hpp"
#include "sweep_angles.hpp"

namespace luding::io {

model::Conventions parse_conventions(const json& j, const std::string& path) {
  model::Conventions c;
  if (j.is_null()) return c;
  expect_object(j, path);
  reject_unknown_keys(j, path,
                      {"above_plastic_limit", "adhesive_reset", "kinematics", "limit_force", "stokes",
                       "tangential_stiffness"});
  if (auto a = optional_choice(j, "above_plastic_limit", path, {"kp_line", "k1_unbounded"}))
    c.above_plastic_limit =
        *a == "kp_line" ? model::AbovePlasticLimit::kp_line : model::AbovePlasticLimit::k1_unbounded;
  if (auto r = optional_choice(j, "adhesive_reset", path, {"consistent", "fixed_k2", "none"}))
    c.adhesive_reset = *r == "consistent" ? model::AdhesiveReset::consistent
                       : *r == "fixed_k2" ? model::AdhesiveReset::fixed_k2
                                          : model::AdhesiveReset::none;
  if (auto l = optional_switch(j, "limit_force", path)) c.limit_force = *l;
  if (auto s = optional_choice(j, "stokes", path, {"local", "impact"}))
    c.stokes = *s == "local" ? model::StokesMode::local : model::StokesMode::impact;
  return c;
}

engine::SolverConfig parse_solver(const json& j, const std::string& path) {
  engine::SolverConfig s;
  if (j.is_null()) return s;
  expect_object(j, path);
  reject_unknown_keys(j, path, {"method", "rel_tol", "abs_tol", "dt", "steps_per_period"});
  std::optional<std::string> method;
  if (j.contains("method")) {
    if (!j.at("method").is_string())
      throw InputError(join_path(path, "method"), "must be a string, got " + show(j.at("method")));
    method = j.at("method").get<std::string>();
  }
  override_solver(s, method, optional_number(j, "rel_tol", path), optional_number(j, "abs_tol", path));
  if (auto dt = optional_number(j, "dt", path))
    s.dt = check_bound(join_path(path, "dt"), Bound::open_closed(0, 1e308), *dt);
  if (auto n = optional_number(j, "steps_per_period", path))
    s.steps_per_period = check_bound(join_path(path, "steps_per_period"), Bound::closed(1, 1e9), *n);
  return s;
}

void override_solver(engine::SolverConfig& s, const std::optional<std::string>& method,
                     const std::optional<double>& rel_tol, const std::optional<double>& abs_tol) {
  if (method) {
    const std::optional<engine::Method> m = engine::method_by_name(*method);
    if (!m) {
      const std::string hint = closest(*method, engine::known_methods());
      throw InputError("solver.method", "unknown method \"" + *method + "\"" +
                                            (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)"));
    }
    s.method = *m;
  }
  if (rel_tol) s.rel_tol = check_bound("solver.rel_tol", Bound::closed_open(1e-16, 1), *rel_tol);
  if (abs_tol) s.abs_tol = check_bound("solver.abs_tol", Bound::open(0, 1), *abs_tol);
}

void override_solver(Case& c, const std::optional<std::string>& method, const std::optional<double>& rel_tol,
                     const std::optional<double>& abs_tol) {
  override_solver(c.solver, method, rel_tol, abs_tol);
  limits::check_solver(c, "");
  // The work budget of the fixed-step engines (dem, verlet) at the run's velocities: the sweep's,
  // else the impact's (a fit's embedded case has neither: io::budget::check_fit).
  const std::vector<double> at_impact{c.scene.approach_speed};
  const auto& v = !c.sweep_velocities.empty() ? c.sweep_velocities : at_impact;
  if (v.front() > 0.0) budget::check_case(c, v);
}

namespace {
constexpr std::size_t kMaxPoints = 1000000;  // path / sweep length guard (huge arrays)
// A velocity range this long is generated in parallel: below, the fill (~50 ns a point) is
// shorter than starting a thread on another CPU (~0.1-0.2 ms).
constexpr std::size_t kParallelFill = 20000;

std::vector<double> parse_path(const json& j, const std::string& path) {
  if (!j.is_array() || j.empty()) throw InputError(path, "must be a non-empty array of overlaps, got " + show(j));
  if (j.size() > kMaxPoints) throw InputError(path, "too many points (" + std::to_string(j.size()) + " > 1000000)");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i)
    out.push_back(check_bound(join_path(path, i), Bound::closed(-1e3, 1e3), as_number(j[i], join_path(path, i))));
  return out;
}

void parse_impact(const json& j, const std::string& path, model::Scene& scene) {
  expect_object(j, path);
  reject_unknown_keys(j, path, {"velocity", "angle_deg"});
  const auto v = optional_number(j, "velocity", path);
  if (!v) throw InputError(join_path(path, "velocity"), "missing (the normal approach speed, > 0)");
  scene.approach_speed = limits::velocity(join_path(path, "velocity"), *v);
  scene.angle_deg = check_bound(join_path(path, "angle_deg"), Bound::closed_open(0, 90),
                                optional_number(j, "angle_deg", path).value_or(0.0));
}

// Contact-point tangential mass and spin levers for solid spheres, I = 2/5 m R² (eq. 12).
void tangential_inertia(const std::vector<Body>& b, model::Scene& s) {
  auto lever = [](const Body& x) { return x.wall ? 0.0 : x.radius / (0.4 * x.mass() * x.radius * x.radius); };
  s.tangential.lever_i = lever(b[0]);
  s.tangential.lever_j = lever(b[1]);
  const double rr = s.tangential.lever_i * b[0].radius + (b[1].wall ? 0.0 : s.tangential.lever_j * b[1].radius);
  s.tangential.m_t = 1.0 / (1.0 / s.pair.m_eff + rr);
}
// The bodies of rigid_body kinematics (model::RigidBody): solid spheres, I = 2/5 m R²; a wall is
// the default infinite body. Filled for every case (fixed_normal engines do not read them).
void rigid_bodies(const std::vector<Body>& b, model::Scene& s) {
  auto body = [](const Body& x) {
    model::RigidBody r;
    if (x.wall) return r;
    r.mass = x.mass();
    r.radius = x.radius;
    r.inertia = 0.4 * r.mass * x.radius * x.radius;
    return r;
  };
  s.body_i = body(b[0]);
  s.body_j = body(b[1]);
}
// Every derived quantity must be a finite, positive double (the table's limits ensure it; this
// is the last line of defence, found necessary by fuzzing).
void check_derived(const Case& c, const Needs& needs, const std::string& path) {
  auto need = [&](const char* what, double x, const std::string& key) {
    if (!(std::isfinite(x) && x > 0.0 && std::isnormal(x)))
      throw InputError(join_path(path, key), std::string("derived ") + what + " = " + number_text(x) +
                                                 " is out of the representable range; check the magnitudes");
  };
  need("R*", c.pair.r_eff, "bodies");
  need("plastic limit overlap delta*", model::delta_star(c.law), std::string("contact.") + model::row("phi_f").name);
  if (needs.mass) {
    need("m*", c.pair.m_eff, "bodies");
    need("tangential mass m_t", c.scene.tangential.m_t, "bodies");
  }
  if (!std::isfinite(c.law.gamma_n))
    throw InputError(join_path(path, std::string("contact.") + model::row("e").name), "derived gamma_n is not finite");
}
}  // namespace

std::vector<double> parse_velocity_list(const json& j, const std::string& path, unsigned threads) {
  if (j.is_array()) {
    if (j.empty()) throw InputError(path, "must be a non-empty array of velocities, got " + show(j));
    if (j.size() > kMaxPoints)
      throw InputError(path, "too many velocities (" + std::to_string(j.size()) + " > 1000000)");
    std::vector<double> v;
    v.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i)
      v.push_back(limits::velocity(join_path(path, i), as_number(j[i], join_path(path, i))));
    return v;
  }
  expect_object(j, path);
  reject_unknown_keys(j, path, {"from", "to", "count", "spacing"});
  auto need = [&](const char* k) {
    auto x = optional_number(j, k, path);
    if (!x) throw InputError(join_path(path, k), "missing");
    return *x;
  };
  const double a = limits::velocity(join_path(path, "from"), need("from"));
  const double b = limits::velocity(join_path(path, "to"), need("to"));
  const double n = check_bound(join_path(path, "count"), Bound::closed(2, double(kMaxPoints)), need("count"));
  if (n != std::floor(n)) throw InputError(join_path(path, "count"), "must be an integer, got " + show(j.at("count")));
  const bool log = optional_choice(j, "spacing", path, {"log", "linear"}).value_or("log") == "log";
  // One pow per point (~50 ns): 20 ms of serial work before a 4e5-point sweep starts, so a long
  // range is filled on the sweep's threads (each point as before: the same doubles).
  std::vector<double> v(static_cast<std::size_t>(n));
  const auto point = [&](std::size_t i) {
    const double s = double(i) / (n - 1.0);
    v[i] = log ? a * std::pow(b / a, s) : a + (b - a) * s;
  };
  if (v.size() < kParallelFill)
    for (std::size_t i = 0; i < v.size(); ++i) point(i);
  else
    engine::parallel_for(v.size(), threads, point);
  v.back() = b;
  return v;
}

namespace {
// A TARGET.json (or a fit SPEC) handed to a case command: say so instead of "unknown key".
void reject_fit_file(const json& j, const std::string& path) {
  if (!path.empty() || j.contains("bodies")) return;
  for (const char* k : {"targets", "free", "synth"})
    if (j.contains(k))
      throw InputError(k, std::string("this is a fit file (TARGET.json or SPEC.json, it has `") + k +
                              "`), not a CASE.json: give it to `ludingcal fit` or `ludingcal synth`");
}
}  // namespace

Case parse_case(const json& j, const Needs& needs, const std::string& path) {
  expect_object(j, path.empty() ? "(top level)" : path);
  reject_fit_file(j, path);
  check_depth(j, path.empty() ? "(top level)" : path);  // a value built in memory, not read by parse_json
  reject_unknown_keys(j, path,
                      {"description", "bodies", "contact", "conventions", "impact", "path", "sweep", "solver", "dem"});
  Case c;
  if (j.contains("description")) {
    if (!j.at("description").is_string())
      throw InputError(join_path(path, "description"), "must be a string, got " + show(j.at("description")));
    c.description = j.at("description").get<std::string>();
  }
  const std::string bp = join_path(path, "bodies");
  if (!j.contains("bodies")) throw InputError(bp, "missing (required here)");
  const Geometry g = parse_bodies(j.at("bodies"), bp, needs.mass, c.bodies);
  c.pair = g.pair;
  const std::string cp = join_path(path, "conventions");
  const json& conv = j.contains("conventions") ? j.at("conventions") : json();
  const model::Conventions conventions = parse_conventions(conv, cp);
  const bool two_sevenths =
      optional_choice(conv.is_object() ? conv : json::object(), "tangential_stiffness", cp, {"k1", "two_sevenths"})
          .value_or("k1") == "two_sevenths";
  if (optional_choice(conv.is_object() ? conv : json::object(), "kinematics", cp, {"fixed_normal", "rigid_body"})
          .value_or("fixed_normal") == "rigid_body")
    c.scene.kinematics = model::Kinematics::rigid_body;
  const json& contact = require_object(j, "contact", path);
  c.resolved["contact"] =
      parse_contact(contact, join_path(path, "contact"), g, c.law, c.scene.tangential, conventions, two_sevenths);
  c.scene.pair = c.pair;
  if (needs.impact || j.contains("impact")) {
    if (!j.contains("impact")) throw InputError(join_path(path, "impact"), "missing (required here)");
    parse_impact(j.at("impact"), join_path(path, "impact"), c.scene);
  }
  if (needs.mass) tangential_inertia(c.bodies, c.scene);
  rigid_bodies(c.bodies, c.scene);
  if (needs.path || j.contains("path")) {
    if (!j.contains("path")) throw InputError(join_path(path, "path"), "missing (required here)");
    c.path = parse_path(j.at("path"), join_path(path, "path"));
  }
  if (needs.sweep || j.contains("sweep")) {
    const json& s = require_object(j, "sweep", path);
    reject_unknown_keys(s, join_path(path, "sweep"), {"velocities", "angles", "speed"});
    if (s.contains("angles")) {  // over the impact angle at one speed (io/sweep_angles.hpp)
      if (s.contains("velocities"))
        throw InputError(join_path(path, "sweep.velocities"), "a sweep runs over velocities or over angles, not both");
      c.sweep_angles = parse_angle_sweep(s, join_path(path, "sweep"));
      c.sweep_velocities = c.sweep_angles.normal_speeds();
    } else {
      if (s.contains("speed")) throw InputError(join_path(path, "sweep.speed"), "only with sweep.angles");
      if (!s.contains("velocities")) throw InputError(join_path(path, "sweep.velocities"), "missing");
      c.sweep_velocities =
          parse_velocity_list(s.at("velocities"), join_path(path, "sweep.velocities"), needs.threads);
    }
  }
  c.solver = parse_solver(j.contains("solver") ? j.at("solver") : json(), join_path(path, "solver"));
  if (j.contains("dem")) {
    c.dem = parse_dem(j.at("dem"), join_path(path, "dem"));
    resolve_limit_force(c, conv, j.at("dem"), path);
  }
  resolve_oblique_dem(c, contact, j.contains("dem") ? j.at("dem") : json(), conv, path);  // oblique replays
  // The engine's method dem:<code> (every caller of engine::collide gets the replay).
  if (j.contains("dem") && needs.mass) c.solver.dem = dem_config(c);
  check_derived(c, needs, path);
  limits::check_case(c, path);
  if (model::has_non_contact(c.law))
    c.notes.push_back(
        "non-contact force f0 (1 + δ/δc) is a reconstruction of the manual's lost formula (docs/model.md eq. 8)");
  if (c.law.conv.adhesive_reset == model::AdhesiveReset::fixed_k2)
    c.notes.push_back(
        "adhesive_reset fixed_k2 is applied once per step by verlet and once per vertex by curve; "
        "the exact and GSL engines use its dt -> 0 limit, the consistent reset (docs/model.md A2)");
  c.resolved["input"] = j;
  c.resolved["pair"] = {
      {"m_eff", std::isfinite(c.pair.m_eff) ? json(c.pair.m_eff) : json(nullptr)},  // null: no mass given
      {"r_eff", c.pair.r_eff}};
  return c;
}

json read_json_file(const std::string& file) { return read_json_bounded(file); }  // io/limits.hpp

Case load_case(const std::string& file, const Needs& needs) {
  try {
    return parse_case(read_json_file(file), needs);
  } catch (const InputError& e) {
    throw InputError(e.path(), e.message() + " (in " + printable(file) + ")");
  }
}

}  // namespace luding::io
