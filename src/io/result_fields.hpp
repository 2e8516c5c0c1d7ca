#pragma once
// The one table of the collision result's fields (issue 19 item 4): key, unit, when it is null,
// when it is written, and its accessor. Every writer visits it: collision_json (results.cpp), the
// streamed write_collision (result_stream.cpp), the fixed-piece sweep point
// (sweep_point_json.cpp), the sweep CSV columns (columns.hpp) and Python's sweep arrays. The rows
// are in key order, the order of every JSON writer (nlohmann's sorted objects). A group row
// (energy, solver, ...) is a nested value each writer lays out itself.
#include <cmath>
#include <iterator>
#include <string_view>
#include <utility>

#include "model/collision.hpp"

namespace luding::io {

enum class FieldNull {
  never,          // a non-finite value is an error (the output is abandoned)
  when_stuck,     // null for a capture (contact_time)
  when_undefined  // null whenever it is not finite (head-on e_t, fixed_normal frames not filled)
};
enum class FieldWhen {
  always,
  stuck,     // captures only
  oblique,   // oblique runs that separate (spin_out is finite): head-on output is unchanged
  events,    // with the events asked for
  velocity,  // sweep points
  angle      // points of an angle sweep (sweep.angles)
};
enum class FieldGroup { none, angle, capture, energy, events, separation, solver, spin_out, stuck, velocity };

struct ResultField {
  const char* key;
  const char* unit;  // SI; "" dimensionless or not a number
  FieldNull null;
  FieldWhen when;
  FieldGroup group;
  double (*get)(const model::CollisionResult&);  // scalar rows (group none)
};

using R = model::CollisionResult;
// The spin and oblique rows write a negative zero as 0 (a rebound with no spin gives −0.0 from
// products such as −(I⁻¹ τ) dt with τ = 0); every other value, and every other row, as computed.
constexpr double unsigned_zero(double x) { return x == 0.0 ? 0.0 : x; }
inline constexpr ResultField kResultFields[] = {
    {"angle_deg", "deg", FieldNull::never, FieldWhen::angle, FieldGroup::angle, nullptr},
    {"capture", "", FieldNull::never, FieldWhen::stuck, FieldGroup::capture, nullptr},
    {"contact_time", "s", FieldNull::when_stuck, FieldWhen::always, FieldGroup::none,
     [](const R& r) { return r.contact_time; }},
    {"energy", "J", FieldNull::never, FieldWhen::always, FieldGroup::energy, nullptr},
    {"events", "", FieldNull::never, FieldWhen::events, FieldGroup::events, nullptr},
    {"exit_velocity", "m/s", FieldNull::never, FieldWhen::always, FieldGroup::none,
     [](const R& r) { return r.exit_velocity; }},
    {"max_force", "N", FieldNull::never, FieldWhen::always, FieldGroup::none, [](const R& r) { return r.max_force; }},
    {"max_overlap", "m", FieldNull::never, FieldWhen::always, FieldGroup::none,
     [](const R& r) { return r.max_overlap; }},
    {"rebound_angle_deg", "deg", FieldNull::when_undefined, FieldWhen::oblique, FieldGroup::none,
     [](const R& r) { return unsigned_zero(r.rebound_angle_deg); }},
    {"residual_overlap", "m", FieldNull::never, FieldWhen::always, FieldGroup::none,
     [](const R& r) { return r.residual_overlap; }},
    {"restitution", "", FieldNull::never, FieldWhen::always, FieldGroup::none,
     [](const R& r) { return r.restitution; }},
    {"restitution_tangential", "", FieldNull::when_undefined, FieldWhen::always, FieldGroup::none,
     [](const R& r) { return unsigned_zero(r.restitution_tangential); }},
    {"separation", "", FieldNull::when_undefined, FieldWhen::oblique, FieldGroup::separation, nullptr},
    {"solver", "", FieldNull::never, FieldWhen::always, FieldGroup::solver, nullptr},
    {"spin_out", "rad/s", FieldNull::never, FieldWhen::oblique, FieldGroup::spin_out, nullptr},
    {"stuck", "", FieldNull::never, FieldWhen::always, FieldGroup::stuck, nullptr},
    {"velocity", "m/s", FieldNull::never, FieldWhen::velocity, FieldGroup::velocity, nullptr},
};

// The `separation` group: the frame of the normal at separation (model::FrameOutcome) and the
// angle the normal turned through since the first contact, in key order; null when not filled.
inline constexpr ResultField kSeparationFields[] = {
    {"normal_turn_deg", "deg", FieldNull::when_undefined, FieldWhen::oblique, FieldGroup::none,
     [](const R& r) { return unsigned_zero(r.normal_turn_deg); }},
    {"rebound_angle_deg", "deg", FieldNull::when_undefined, FieldWhen::oblique, FieldGroup::none,
     [](const R& r) { return unsigned_zero(r.separation.rebound_angle_deg); }},
    {"restitution", "", FieldNull::when_undefined, FieldWhen::oblique, FieldGroup::none,
     [](const R& r) { return unsigned_zero(r.separation.restitution); }},
    {"restitution_tangential", "", FieldNull::when_undefined, FieldWhen::oblique, FieldGroup::none,
     [](const R& r) { return unsigned_zero(r.separation.restitution_tangential); }},
};

// An oblique result that separated carries spin_out (and the oblique rows); head-on none.
inline bool oblique_result(const R& r) { return std::isfinite(r.spin_out_i); }

// What a writer adds besides the result: the events, the point's velocity, its angle.
struct FieldContext {
  bool events = false, velocity = false, angle = false;
};
// A scalar row's value is written as null (else a number, which must then be finite).
inline bool field_null(const ResultField& f, const R& r, double x) {
  if (std::isfinite(x)) return false;
  return f.null == FieldNull::when_undefined || (f.null == FieldNull::when_stuck && r.stuck);
}

// The row of a key (a compile-time lookup for the CSV column lists).
constexpr const ResultField& result_field(std::string_view key) {
  for (const ResultField& f : kResultFields)
    if (key == f.key) return f;
  throw "unknown result field";  // not constant: a wrong key fails to compile
}

// A CSV cell of a sweep row: a scalar row of the table (spin_out's two components by name).
struct CsvCell {
  const char* name;
  const char* unit;
  double (*get)(const R&);
};
constexpr CsvCell csv_cell(std::string_view key) {
  const ResultField& f = result_field(key);
  return {f.key, f.unit, f.get};
}
// `sweep --csv` after the velocity (the stuck column sits before contact_time: columns.hpp).
inline constexpr CsvCell kSweepCsvCells[] = {csv_cell("restitution"),      csv_cell("contact_time"),
                                             csv_cell("max_overlap"),      csv_cell("max_force"),
                                             csv_cell("residual_overlap"), csv_cell("exit_velocity")};
// Oblique sweeps go on with these (empty cells for a capture).
inline constexpr CsvCell kTangentialSweepCsvCells[] = {
    csv_cell("restitution_tangential"),
    {"spin_out_i", result_field("spin_out").unit, [](const R& r) { return unsigned_zero(r.spin_out_i); }},
    {"spin_out_j", result_field("spin_out").unit, [](const R& r) { return unsigned_zero(r.spin_out_j); }}};

// Row I of kResultFields as a type. A visitor takes it as a `const ResultField&` (the conversion)
// or, to fold the row's properties at compile time, as Row<I> (the fixed-piece sweep point).
template <std::size_t I>
struct Row {
  static constexpr const ResultField& field = kResultFields[I];
  constexpr operator const ResultField&() const { return field; }
};

// What decides which rows are written, read from the result once per visit (a writer's stores
// into its text may alias the result, so a test repeated per row is a reload per row).
struct FieldState {
  bool stuck, oblique;
  FieldContext x;
};
constexpr bool row_present(const ResultField& f, FieldState s) {
  switch (f.when) {
    case FieldWhen::always: return true;
    case FieldWhen::stuck: return s.stuck;
    case FieldWhen::oblique: return s.oblique;
    case FieldWhen::events: return s.x.events;
    case FieldWhen::velocity: return s.x.velocity;
    case FieldWhen::angle: return s.x.angle;
  }
  return false;
}

// Visits the rows written for r in key order: v.number(Row<I>, value) for a scalar, v.group(Row<I>).
// Unrolled at compile time over the table (each row a constant: its accessor inlined, its key's
// length known), so a writer that visits costs what the hand-written sequence cost.
template <std::size_t I, class V>
[[gnu::always_inline]] inline void visit_row(const R& r, FieldState s, V& v) {
  constexpr const ResultField& f = kResultFields[I];
  if (!row_present(f, s)) return;
  if constexpr (f.group == FieldGroup::none)
    v.number(Row<I>{}, f.get(r));
  else
    v.group(Row<I>{});
}
template <class V, std::size_t... I>
[[gnu::always_inline]] inline void visit_rows(const R& r, FieldState s, V& v, std::index_sequence<I...>) {
  (visit_row<I>(r, s, v), ...);
}
template <class V>
[[gnu::always_inline]] inline void visit_result(const R& r, FieldContext x, V&& v) {
  visit_rows(r, FieldState{r.stuck, oblique_result(r), x}, v, std::make_index_sequence<std::size(kResultFields)>{});
}

}  // namespace luding::io
