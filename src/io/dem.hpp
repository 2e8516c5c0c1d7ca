#pragma once
// `dem` section ↔ dem/ types, and the JSON of replays (docs/cli.md "dem"). Every key of the
// section is validated here; keys a code does not have are refused, not ignored.
#include <nlohmann/json.hpp>
#include <string>

#include "case.hpp"
#include "columns.hpp"
#include "dem/exports.hpp"
#include "dem/replay.hpp"
#include "dem_section.hpp"
#include "engine/collide.hpp"
#include "engine/curve.hpp"
#include "model/collision.hpp"

namespace luding::io {

// Parses `dem` (path names it in errors). The checks that need the rest of the case run in
// check_dem (called by the commands, which know the case is complete).
DemSection parse_dem(const nlohmann::json& j, const std::string& path);

// Refuses case content a replay cannot honour (f0 in a code without it, Legendre damping,
// oblique impacts, ...); InputError names the key.
void check_dem(const Case& c);

// One setting per physical switch: conventions.limit_force, when given, is also the replay's
// limitForce. A dem.limit_force that says otherwise, or conventions.limit_force: true with a code
// that has no limitForce, is an InputError naming both keys. `conventions` / `dem`: the sections.
void resolve_limit_force(Case& c, const nlohmann::json& conventions, const nlohmann::json& dem, const std::string& path);

// dem.tangential, the tan_luding ratio properties in `contact` and conventions.tangential_stiffness
// for oblique replays (io/dem_oblique.cpp): into c.dem.oblique; InputError for a key the code or
// tangential model does not read. Called for every case (the ratio keys need a dem section).
void resolve_oblique_dem(Case& c, const nlohmann::json& contact, const nlohmann::json& dem,
                         const nlohmann::json& conventions, const std::string& path);

// The engine's method dem:<code> for this case (c.solver.dem; the bodies must have masses).
engine::DemConfig dem_config(const Case& c);
// The same configuration with the replay off: the continuum answer of the case's own method.
engine::SolverConfig continuum(const engine::SolverConfig& s);

dem::Params dem_params(const Case& c);
double dem_dt(const Case& c);                             // dt resolved from dt or steps_per_period
dem::ReplaySetup replay_setup(const Case& c, double v0);  // v0: the approach speed

// `collide` with dem: the replay's collision (events included) + "dem" block + "continuum" (the
// case's method without dem) + "difference"; a start gap on a whole number of steps adds a note.
nlohmann::json dem_collision_json(const Case& c);
// A start gap within round-off of a whole number k of steps v0 dt (law: for dt on kp): the note
// with e for the first contact detected on step k and on step k + 1; "" otherwise.
std::string whole_step_note(const Case& c, const model::LawParams& law, double v);
// The whole `collide` result with dem (header + dem_collision_json); a trajectory (--csv,
// --plot) is refused: the replay records none.
nlohmann::json dem_collide_result(const Case& c);
// The `sweep` result with dem (docs/dialects.md "Replay"), in memory: the JSON document, or with
// `csv` its CSV; `plot` (a --plot was asked for) is refused. The commands stream it
// (stream_sweep with SweepRequest::dem).
std::string dem_sweep_text(const Case& c, bool csv, bool plot);
// The "dem" block of a replay's result r (code, dt, steps, phases, the energy left unbalanced).
nlohmann::json dem_block(const Case& c, const model::CollisionResult& r);
// One sweep point: the replay's collision (no events) + "dem" + "velocity".
nlohmann::json dem_point_json(const Case& c, const model::CollisionResult& r, double v);
// Its CSV row (kDemSweepCsvHeader); an oblique replay (`oblique`: impact.angle_deg ≠ 0) goes on
// with the continuum oblique sweep's cells (kTangentialSweepCsvCells, empty for a pair that sticks).
void append_dem_sweep_csv(std::string& out, double v, const model::CollisionResult& r, bool oblique = false);
inline const std::string kDemSweepCsvHeader =
    "velocity,restitution,stuck,contact_time,max_overlap,max_force,exit_velocity,restitution_min,restitution_max\n";
// An oblique replay's: the same, then the columns of kTangentialSweepColumns (io/columns.hpp).
inline const std::string kDemSweepObliqueCsvHeader =
    kDemSweepCsvHeader.substr(0, kDemSweepCsvHeader.size() - 1) + "," + csv_header(kTangentialSweepColumns);
// `curve` with dem: the "dem" block; the points (one routine call per path step, {overlap, force,
// delta_max}) are streamed by stream_curve through engine::dem_curve.
nlohmann::json dem_curve_head(const Case& c);
// The number of routine calls of the case's dem curve; InputError (dem.path_step) when missing or
// above engine::kMaxDemCurveCalls.
long dem_curve_calls(const Case& c);

// Export input for `target` from a case (parameters as resolved there).
dem::ExportInput export_input(const Case& c, const std::string& target);

}  // namespace luding::io
