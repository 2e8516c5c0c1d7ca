#pragma once
// One work budget (docs/cli.md "Work budget", issue 21): every command that can run long
// estimates its work before it starts and refuses above a documented limit (InputError, exit 2,
// naming the keys and the estimate). The exact and GSL solvers cost ~1-10 µs per collision and
// their counts are bounded by the input limits (1e6 velocities, 2e6 curve points); what is left
// unbounded by those are the fixed-step engines (DEM replays, Verlet), whose work is
// steps × phases × velocities, and the fit, whose work is evaluations × data.
#include <string>
#include <vector>

#include "case.hpp"

namespace luding::io {
struct Target;
}

namespace luding::io::budget {

// Fixed steps (DEM replay or Verlet steps) of one command: 2e8 ≈ 4 s at the 22 ns a LIGGGHTS
// replay step costs here (docs/benchmarks.md "Hardening"). `dem` phases × steps at 4096 phases,
// a 40 s collide or a fit at steps_per_period 1e5 × 64 phases are far above it.
inline constexpr double kMaxSteps = 2e8;
// Collisions of one fit (objective evaluations × collision data): 1e8 ≈ 1-5 min at 0.5-3 µs each;
// the fit's default budget stays far below it (fit/optimizer.hpp default_budget).
inline constexpr double kMaxCollisions = 1e8;

// The fixed-step work of one run of the case at each velocity: DEM phases × steps per replay
// (approach start_gap/(v dt) + the contact), or Verlet steps per collision; 0 for the exact and
// GSL solvers. The contact is first bounded by the replay's own stuck limit (100 t_c on k1); only
// when that bound passes the limit are contact times taken from the exact (or GSL) solver, at up
// to 1024 velocities of the sorted list, each standing for its share (≤ ~10 ms).
double fixed_steps(const Case& c, const std::vector<double>& velocities);

// Refuses a case whose fixed-step work over `velocities` passes kMaxSteps: InputError naming the
// keys that set it (dem.phases, dem.dt / dem.steps_per_period, dem.start_gap, solver.dt /
// solver.steps_per_period, sweep.velocities) and the estimate.
void check_case(const Case& c, const std::vector<double>& velocities);

// Refuses a fit whose work passes the limits: evaluations × collision data (kMaxCollisions) and,
// for a `dem` case, evaluations × Σ data phases × steps (kMaxSteps). `evaluations` is the budget
// the fit will use (given, or the default); `given` says whether the user wrote it (the key named).
void check_fit(const Target& t, long evaluations, bool given);

}  // namespace luding::io::budget
