#pragma once
// `dem` section ↔ dem/ types, and the JSON of replays (docs/cli.md "dem"). Every key of the
// section is validated here; keys a code does not have are refused, not ignored.
#include <nlohmann/json.hpp>
#include <string>

#include "case.hpp"
#include "dem/exports.hpp"
#include "dem/replay.hpp"
#include "dem_section.hpp"

namespace luding::io {

// Parses `dem` (path names it in errors). The checks that need the rest of the case run in
// check_dem (called by the commands, which know the case is complete).
DemSection parse_dem(const nlohmann::json& j, const std::string& path);

// Refuses case content a replay cannot honour (f0 in a code without it, Legendre damping,
// oblique impacts, ...); InputError names the key.
void check_dem(const Case& c);

dem::Params dem_params(const Case& c);
double dem_dt(const Case& c);                             // dt resolved from dt or steps_per_period
dem::ReplaySetup replay_setup(const Case& c, double v0);  // v0: the approach speed

// `collide` with dem: replay fields + "dem" block + "continuum" (exact solver) + "difference".
nlohmann::json dem_collision_json(const Case& c);
// The whole `collide` result with dem (header + dem_collision_json); a trajectory (--csv,
// --plot) is refused: the replay records none.
nlohmann::json dem_collide_result(const Case& c);
// The `sweep` result with dem (docs/dialects.md "Replay"): the JSON document, or with `csv` its
// CSV; `plot` (a --plot was asked for) is refused.
std::string dem_sweep_text(const Case& c, bool csv, bool plot);
// One sweep point (replay fields at velocity v).
nlohmann::json dem_point_json(const Case& c, double v, dem::PhaseSummary* out = nullptr);
// `curve` with dem: one routine call per path step; "points": [{overlap, force, delta_max}].
nlohmann::json dem_curve_json(const Case& c);

// Export input for `target` from a case (parameters as resolved there).
dem::ExportInput export_input(const Case& c, const std::string& target);

}  // namespace luding::io
