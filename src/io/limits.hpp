#pragma once
// The limits of the input (docs/cli.md "Limits"): the size and shape of a JSON file, the one
// velocity range, and the scales of a collision that double precision can resolve. Each refusal
// is an InputError (exit 2) that names the key, the value and the limit.
#include <cstddef>
#include <string>

#include "case.hpp"
#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::io::limits {

// JSON input (json_read.hpp parse_json): a 1e6-point path is ~25 MB, a TARGET with 1e5 data ~6 MB.
inline constexpr std::size_t kMaxInputBytes = std::size_t(32) << 20;  // 32 MiB
inline constexpr std::size_t kMaxValues = 4000000;
inline constexpr int kMaxDepth = 32;  // the deepest valid file (a TARGET's case.bodies[i]) has 4

// One velocity range for impact.velocity, sweep.velocities (list and range) and fit targets [m/s].
inline constexpr double kMaxVelocity = 1e6;
double velocity(const std::string& path, double v);  // returns v, or throws: not in (0, kMaxVelocity]

// Scale window: a quantity whose scale s lies in [kTiny, kHuge] keeps every part of it down to
// ε s a normal double, so the energy ledger closes to ~1e-9 of the impact energy
// (kTiny = DBL_MIN / ε ≈ 1e-292, kHuge = DBL_MAX ε ≈ 4e292).
double tiny();
double huge();

// The law's stiffnesses must be normal doubles (k1 = 5e-324 made kc = kc/k1 · k1 round to 0).
void check_law(const model::LawParams& law, const std::string& contact_path);
// A collision at normal speed v (path names the velocity key): impact energy m* v²/2, overlap
// scale v √(m*/k1), force scale v √(m* k1), time scale √(m*/k1) all inside the window.
void check_collision(const model::LawParams& law, const model::Pair& pair, double v, const std::string& path);

// Damping ratio ζ = γn / (2 √(m* k1)) at most 1/√ε ≈ 6.7e7: beyond it the fast transient m*/γn
// and the slow creep γn/k1 differ by ζ² > 1/ε, more than one double time variable resolves.
double max_damping_ratio();
// Oblique impacts: tangential damping ratio γt / (2 √(m_t k_t)) at most 1e3 (measured: the
// tangential accounts of integrate/tangential drift past 1e-9 of the impact energy near 1e4).
inline constexpr double kMaxTangentialDampingRatio = 1e3;
// Pull-off force over the impact force scale, κ = |f0| / (v √(m* k1)), at most 1e4: the well
// depth then exceeds the impact energy by ~κ², and the accounts cancel terms that large.
inline constexpr double kMaxPullOffRatio = 1e4;
// Verlet (solver.method "verlet"): the step must be stable on the stiffest line kp with the
// dashpot, dt √(kp/m*) < 2 (√(1 + ζp²) − ζp), ζp = γn / (2 √(m* kp)); else the scheme diverges.
void check_solver(const Case& c, const std::string& path);

// All of the above for a parsed case: its law, and when the mass is known its impact and the
// slowest and fastest sweep velocity (every scale is monotone in v). `path` is the case's path.
void check_case(const Case& c, const std::string& path);

}  // namespace luding::io::limits
