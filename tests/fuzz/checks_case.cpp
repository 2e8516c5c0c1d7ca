// Fuzz property of CASE.json parsing (interface.md): every input either yields a case whose
// law satisfies the restrictions of docs/model.md §2 (and whose derived quantities are finite),
// or is refused with io::InputError. Then the quasi-static curve of a short path must be finite.
#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include "case_mutator.hpp"
#include "checks.hpp"
#include "engine/curve.hpp"
#include "invariants.hpp"
#include "io/budget.hpp"
#include "io/case.hpp"
#include "io/error.hpp"
#include "io/json_read.hpp"
#include "model/branch.hpp"
#include "model/params.hpp"

namespace luding::fuzz {

namespace {
constexpr const char* kTarget = "case";
constexpr std::size_t kMaxCurvePoints = 32;  // bounded work per input

void require(bool ok, const std::string& what) {
  if (!ok) fail(kTarget, what);
}
// The case's own path (first points) or a default one through every branch, in units of δ*.
std::vector<double> curve_path(const io::Case& c) {
  if (!c.path.empty()) return {c.path.begin(), c.path.begin() + std::min(c.path.size(), kMaxCurvePoints)};
  const double ds = model::delta_star(c.law);
  return {0.0, 0.6 * ds, 0.05 * ds, 1.5 * ds, 0.02 * ds, 3.0 * ds, -0.5 * c.law.delta_c, 0.0};
}

void check_curve(const io::Case& c) {
  const model::LawParams& p = c.law;
  const std::vector<double> path = curve_path(c);
  double reach = 0.0;
  for (double x : path) reach = std::max(reach, std::fabs(x));
  // Only where the exact curve is representable: |F| ≤ (kp + kc) max|δ| + |f0| (eq. 5, 7, 8).
  const double bound = (p.kp + p.kc) * reach + std::fabs(p.f0);
  if (!(bound < 1e300)) return;
  const engine::Curve curve = engine::quasi_static_curve(p, path);
  require(!curve.vertices.empty(), "quasi_static_curve returned no vertex");
  require(curve.vertices.size() <= 16 * path.size(), "quasi_static_curve: " + std::to_string(curve.vertices.size()) +
                                                         " vertices for " + std::to_string(path.size()) +
                                                         " path points");
  const auto [lo, hi] = std::minmax_element(path.begin(), path.end());
  for (const engine::Vertex& v : curve.vertices) {
    const std::string at = " at vertex overlap " + num(v.overlap);
    require(std::isfinite(v.overlap) && std::isfinite(v.force) && std::isfinite(v.f_hys),
            "non-finite vertex: force " + num(v.force) + ", f_hys " + num(v.f_hys) + at);
    require(std::isfinite(v.delta_max) && v.delta_max >= 0.0, "vertex delta_max = " + num(v.delta_max) + at);
    require(v.overlap >= *lo && v.overlap <= *hi, "vertex outside the path range" + at);
    // The branch continued on after a vertex lies on the vertex's side of δ = 0 (interface.md).
    if (v.overlap > 0.0)
      require(model::in_contact(v.branch), std::string("open branch ") + model::branch_name(v.branch) + at);
    if (v.overlap < 0.0)
      require(!model::in_contact(v.branch), std::string("contact branch ") + model::branch_name(v.branch) + at);
    require(std::fabs(v.force) <= 1.000001 * bound + 1e-300,
            "vertex force " + num(v.force) + " beyond (kp + kc) max|δ| + |f0|" + at);
  }
  require(curve.vertices.front().overlap == path.front(), "first vertex is not the first path point");
}

// The work budget (io/budget.hpp, issue 21) of a validated case at its impact: a finite,
// non-negative estimate, and a refusal only as InputError (exit 2), never another exception.
void check_budget(const io::Case& c, const io::Needs& n) {
  if (!n.impact || !(c.scene.approach_speed > 0.0) ||
      !(c.dem.on || c.solver.method.family == engine::MethodFamily::verlet))
    return;
  try {
    const double steps = io::budget::fixed_steps(c, {c.scene.approach_speed});
    require(steps >= 0.0, "budget: estimate " + num(steps) + " steps");
    io::budget::check_case(c, {c.scene.approach_speed});
  } catch (const io::InputError&) {
  } catch (const std::exception& e) {
    fail(kTarget, std::string("budget threw a non-InputError exception: ") + e.what());
  }
}

const io::Needs kNeeds[] = {{},
                            {.mass = true},
                            {.mass = true, .impact = true},
                            {.path = true},
                            {.sweep = true},
                            {.mass = true, .impact = true, .path = true, .sweep = true}};
}  // namespace

void check_case_input(const std::uint8_t* data, std::size_t size) {
  nlohmann::json j;
  try {
    j = io::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz input");
  } catch (const io::InputError&) {  // invalid JSON, or over a limit of io/limits.hpp (depth, duplicates)
    // Not JSON (io::read_json_file refuses it with InputError): read the bytes as edits of a
    // valid case instead, which reaches the numeric limits much faster (case_mutator.hpp).
    j = mutated_case(data, size);
  }
  bool curve_done = false;
  for (const io::Needs& n : kNeeds) {
    io::Case c;
    try {
      c = io::parse_case(j, n);
    } catch (const io::InputError&) {
      continue;
    } catch (const std::exception& e) {
      fail(kTarget, std::string("parse_case threw a non-InputError exception: ") + e.what());
    } catch (...) {
      fail(kTarget, "parse_case threw a non-std exception");
    }
    check_case(kTarget, c, n);
    check_budget(c, n);
    if (curve_done) continue;
    curve_done = true;
    try {
      check_curve(c);
    } catch (const std::exception& e) {
      fail(kTarget, std::string("quasi_static_curve threw on a validated case: ") + e.what());
    }
  }
}

}  // namespace luding::fuzz
