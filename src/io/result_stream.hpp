#pragma once
// Sweep and curve results written to an Output as they are produced (interface.md "Results"):
// no DOM of the whole result, numbers in shortest round-trip form. The JSON is the document the
// nlohmann mapping of io/results.hpp would give (same keys, same order, same layout); the CSV
// has the columns of docs/cli.md.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case.hpp"
#include "columns.hpp"
#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "json_stream.hpp"
#include "model/collision.hpp"
#include "output.hpp"

namespace luding::io {

// One collision as collision_json (+ "velocity" when given), keys sorted. A non-finite number
// throws NonFiniteNumber, except in the nullable contact_time (a capture) and
// restitution_tangential (head-on), written as null.
void write_collision(JsonStream& js, const model::CollisionResult& r, bool with_events, const double* velocity,
                     const double* angle = nullptr);

// The same text for a point of a sweep's "points" (its separator first: "\n    {" for the first
// point, ",\n    {" after), without events, in one append from fixed pieces: a sweep's JSON is
// mostly these. Returns false, having written nothing, when write_collision must do it: a
// non-finite number where one is needed (write_collision names it) or a name to escape.
bool append_sweep_point_json(std::string& out, const model::CollisionResult& r, double velocity, bool first);

struct SweepRequest {
  const model::LawParams& law;
  const model::Scene& scene;
  const std::vector<double>& velocities;
  const engine::SolverConfig& solver;
  engine::SweepOptions options;
  // A sweep with dem (solver.dem on, docs/dialects.md): each point is written as dem_point_json
  // (its CSV: kDemSweepCsvHeader), no sticking windows and no timing follow.
  const Case* dem = nullptr;
};

// Runs the sweep block by block and streams it: JSON (`head` holds the members that come before
// "points": configuration, derived, ludingcal, notes) or CSV. `also`, when set, sees every block
// after it is formatted (a plot keeps e(v), the Python module the points). Memory: one block of
// results, the text of one block and one byte per point, plus what `also` keeps. A non-finite
// number where the result needs one ends the sweep with abandon_non_finite.
engine::SweepSummary stream_sweep(const SweepRequest& q, const nlohmann::json& head, bool csv, Output& out,
                                  const engine::BlockSink& also = {});

// A curve: JSON (head + "points" when dense + "vertices") or CSV (dense points, else vertices);
// a non-finite number ends it with abandon_non_finite. `dem` (a case with dem.path_step): its
// code's fixed-step path (engine::dem_curve) is streamed as "points" after the head, in JSON only.
void stream_curve(const engine::Curve& c, const nlohmann::json& head, bool csv, Output& out,
                  const Case* dem = nullptr);

// The CSV line of one sweep point: velocity,restitution,stuck,contact_time,max_overlap,max_force,
// residual_overlap,exit_velocity. A non-finite number throws NonFiniteNumber naming its column,
// except the contact_time of a capture (an empty cell).
// `oblique`: the row goes on with kTangentialSweepColumns.
void append_sweep_csv(std::string& out, double velocity, const model::CollisionResult& r, bool oblique = false);

// Throws std::logic_error (exit 1): a non-finite number at `where` ("points[7].max_force") was
// about to be written. The Output is then destroyed without commit: an -o temporary is removed.
[[noreturn]] void abandon_non_finite(const std::string& where);
// A point of an angle sweep (sweep.angles): angle_deg, the oblique row, rebound_angle_deg.
void append_angle_sweep_csv(std::string& out, double angle, double velocity, const model::CollisionResult& r);
std::string angle_sweep_csv_header();  // angle_deg [deg], the oblique sweep's columns, rebound_angle_deg [deg]
inline const std::string kSweepCsvHeader = csv_header(kSweepColumns);  // with units (io/columns.hpp)
inline const std::string kSweepObliqueCsvHeader = csv_header(kSweepColumns, kTangentialSweepColumns);

}  // namespace luding::io
