#pragma once
// CASE.json (docs/cli.md) → validated model / engine types. Every parameter is checked once,
// here, with the manual's restrictions; errors name the JSON path and the value.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dem_section.hpp"
#include "sweep_angles.hpp"
#include "engine/collide.hpp"
#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::io {

struct Body {
  bool wall = false;
  double radius = NAN;   // [m]; infinite for a wall
  double density = NAN;  // [kg/m³]
  double youngs = NAN;   // [Pa]; NaN: not given (rigid for a wall)
  double poisson = NAN;
  double mass() const;
};

// What the calling command needs from the case (only that is required).
struct Needs {
  bool mass = false;    // collide, sweep, fit: densities
  bool impact = false;  // collide
  bool path = false;    // curve
  bool sweep = false;   // sweep
  // Threads a long velocity range is generated on (0: every core): the sweep's own --threads.
  unsigned threads = 0;
};

struct Case {
  std::string description;  // the file's free text ("" if none): plot titles
  std::vector<Body> bodies;
  model::LawParams law;
  model::Pair pair;
  model::Scene scene;  // pair, impact and tangential model (when mass is known)
  std::vector<double> path;
  std::vector<double> sweep_velocities;  // with sweep.angles: the normal speeds |v| cos θ
  AngleSweep sweep_angles;                // sweep.angles (empty: a velocity sweep)
  engine::SolverConfig solver;
  DemSection dem;                  // `dem` (docs/cli.md "dem"): replay a DEM code at its time step
  nlohmann::json resolved;         // what the parser resolved beyond the law (input, switches); see io/echo.hpp
  std::vector<std::string> notes;  // e.g. reconstructed non-contact force, fixed_k2 in a continuous engine
};

Case parse_case(const nlohmann::json& j, const Needs& needs, const std::string& path = "");
nlohmann::json read_json_file(const std::string& file);  // InputError on unreadable / bad JSON
Case load_case(const std::string& file, const Needs& needs);

// Pieces reused by the fit (TARGET.json embeds a case).
model::Conventions parse_conventions(const nlohmann::json& j, const std::string& path);
engine::SolverConfig parse_solver(const nlohmann::json& j, const std::string& path);
std::vector<double> parse_velocity_list(const nlohmann::json& j, const std::string& path, unsigned threads = 1);

// Command-line overrides of the solver (--method, --rel-tol, --abs-tol); validated like the file.
void override_solver(engine::SolverConfig& s, const std::optional<std::string>& method,
                     const std::optional<double>& rel_tol, const std::optional<double>& abs_tol);
// The same on a whole case (--method / --rel-tol / --abs-tol, the Python keywords), then the
// solver's limits (--method verlet: the step must be stable, io/limits.hpp).
void override_solver(Case& c, const std::optional<std::string>& method, const std::optional<double>& rel_tol,
                     const std::optional<double>& abs_tol);

}  // namespace luding::io
