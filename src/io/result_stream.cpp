#include "result_stream.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>

#include "number_format.hpp"
#include "result_fields.hpp"
#include "results.hpp"

namespace luding::io {

namespace {
void write_energy(JsonStream& js, const model::Energy& e, const std::string& method) {
  js.key("energy").begin_object().member("friction", e.friction).member("impact", e.impact).member("left", e.left);
  if (method == "verlet") js.member("note", kVerletEnergyNote);
  js.member("plastic", e.plastic).member("rebound", e.rebound).member("viscous", e.viscous).end_object();
}

void write_events(JsonStream& js, const std::vector<model::Event>& events) {
  js.key("events").begin_array();
  for (const auto& e : events) {
    js.begin_object().member("branch", model::branch_name(e.branch)).member("force", e.force);
    js.member("kind", model::event_name(e.kind)).member("overlap", e.overlap).member("t", e.t).end_object();
  }
  js.end_array();
}

}  // namespace

namespace {
// write_collision's visitor of the field table (io/result_fields.hpp), keys in table order.
struct StreamWriter {
  JsonStream& js;
  const model::CollisionResult& r;
  const double* velocity;
  const double* angle;
  void number(const ResultField& f, double x) {
    if (field_null(f, r, x))
      js.member_or_null(f.key, x);
    else
      js.member(f.key, x);
  }
  void group(const ResultField& f) {
    switch (f.group) {
      case FieldGroup::capture:
        js.key(f.key).begin_object();
        if (r.orbit)
          js.member("kind", "orbit").member("overlap_high", r.orbit_high).member("overlap_low", r.orbit_low);
        else
          js.member("kind", "rest").member("rest_overlap", r.rest_overlap);
        js.end_object();
        break;
      case FieldGroup::energy: write_energy(js, r.energy, r.solver.method); break;
      case FieldGroup::events: write_events(js, r.events); break;
      case FieldGroup::separation:
        js.key(f.key).begin_object();
        for (const ResultField& s : kSeparationFields) number(s, s.get(r));
        js.end_object();
        break;
      case FieldGroup::solver:
        js.key(f.key).begin_object().member("events", r.solver.events).member("method", r.solver.method);
        js.member("rhs_evaluations", r.solver.rhs_evaluations).member("steps", r.solver.steps).end_object();
        break;
      case FieldGroup::spin_out:
        js.key(f.key).begin_array().number(unsigned_zero(r.spin_out_i)).number(unsigned_zero(r.spin_out_j));
        js.end_array();
        break;
      case FieldGroup::stuck: js.member(f.key, r.stuck); break;
      case FieldGroup::velocity: js.member(f.key, *velocity); break;
      case FieldGroup::angle: js.member(f.key, *angle); break;
      case FieldGroup::none: break;
    }
  }
};
}  // namespace

void write_collision(JsonStream& js, const model::CollisionResult& r, bool with_events, const double* velocity,
                     const double* angle) {
  js.begin_object();
  visit_result(r, {with_events, velocity != nullptr, angle != nullptr}, StreamWriter{js, r, velocity, angle});
  js.end_object();
}

void append_sweep_csv(std::string& out, double velocity, const model::CollisionResult& r, bool oblique) {
  char buf[11 * (kNumberChars + 1)];
  char* p = buf;
  if (!std::isfinite(velocity)) throw NonFiniteNumber(kSweepColumns[0].name);
  p = csv_number(p, velocity);
  for (std::size_t i = 0; i < std::size(kSweepCsvCells); ++i) {  // the field table's cells
    *p++ = ',';
    if (i == 1) *p++ = r.stuck ? '1' : '0', *p++ = ',';  // the stuck column sits before contact_time
    const double x = kSweepCsvCells[i].get(r);
    if (std::isfinite(x))
      p = csv_number(p, x);
    else if (!(i == 1 && r.stuck))
      throw NonFiniteNumber(kSweepCsvCells[i].name);
    // else: the contact_time of a capture is undefined, an empty cell
  }
  if (oblique) {  // kTangentialSweepCsvCells: undefined only for a capture (an empty cell)
    for (const CsvCell& c : kTangentialSweepCsvCells) {
      *p++ = ',';
      const double x = c.get(r);
      if (std::isfinite(x))
        p = csv_number(p, x);
      else if (!r.stuck)
        throw NonFiniteNumber(c.name);
    }
  }
  *p++ = '\n';
  out.append(buf, p);
}

std::string angle_sweep_csv_header() {
  static constexpr Column angle[] = {{"angle_deg", result_field("angle_deg").unit}};
  static constexpr Column rebound[] = {{"rebound_angle_deg", result_field("rebound_angle_deg").unit}};
  std::string h = csv_header(angle, kSweepColumns), t = csv_header(kTangentialSweepColumns);
  h.back() = ',', t.back() = ',';
  return h + t + csv_header(rebound);
}

void append_angle_sweep_csv(std::string& out, double angle, double velocity, const model::CollisionResult& r) {
  char b[kNumberChars];
  if (!std::isfinite(angle)) throw NonFiniteNumber("angle_deg");
  out.append(b, csv_number(b, angle));
  out += ',';
  append_sweep_csv(out, velocity, r, true);
  out.back() = ',';  // the row goes on with the rebound angle (empty when undefined)
  if (std::isfinite(r.rebound_angle_deg)) out.append(b, csv_number(b, r.rebound_angle_deg));
  out += '\n';
}

void abandon_non_finite(const std::string& where) {
  throw std::logic_error("internal error: the result holds a non-finite number at " + where +
                         "; the output is abandoned (an -o file is not written)");
}

}  // namespace luding::io
