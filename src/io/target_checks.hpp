#pragma once
// Checks of a parsed TARGET before any fitting (docs/fit.md "Input checks"): unit slips, data no
// parameter set can reach, and what the chosen DEM code (case.dem) or export can represent.
// Errors throw InputError naming the JSON path and the value (exit 2); the plausible-but-unusual
// inputs come back as warnings, each naming the key, the value and the likely unit.
#include <optional>
#include <string>
#include <vector>

#include "io/target.hpp"

namespace luding::io {

// Plausibility ranges of the unit checks (SI units expected).
inline constexpr double kMinDensity = 100.0, kMaxDensity = 25000.0;  // [kg/m³]: foams … osmium 22,590
inline constexpr double kMinRadius = 1e-7, kMaxRadius = 0.05;        // [m]
inline constexpr double kMaxVelocity = 100.0;                        // [m/s]

// Unit slips and unreachable data. Throws InputError for restitution > 1 and for a pull-off above
// the Hertz force scale of the data; returns the warnings (density, radius, velocity).
std::vector<std::string> check_units(const Target& t);

// case.dem: what the code's routine lacks (Yade sphere–wall: no plasticity, no adhesion; codes
// without f0). Throws InputError naming free.<symbol>.
void check_dem_capabilities(const Target& t);

// --export CODE before fitting: LAMMPS takes only the elastic limit kp = k1, which no Luding
// contact is: always refused (InputError naming the first free plastic/adhesive parameter).
void check_export_capabilities(const Target& t, const std::optional<std::string>& code);

// The peak force of the fastest impact on a linear spring of the Hertz-equivalent k_H (eq. 1):
// v √(m* k_H). NaN without a modulus, masses or a collision velocity.
double hertz_force_scale(const Target& t);

}  // namespace luding::io
