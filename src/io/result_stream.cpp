#include "result_stream.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>

#include "number_format.hpp"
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

void write_collision(JsonStream& js, const model::CollisionResult& r, bool with_events, const double* velocity) {
  js.begin_object();
  if (r.stuck) {
    js.key("capture").begin_object();
    if (r.orbit)
      js.member("kind", "orbit").member("overlap_high", r.orbit_high).member("overlap_low", r.orbit_low);
    else
      js.member("kind", "rest").member("rest_overlap", r.rest_overlap);
    js.end_object();
  }
  if (r.stuck)
    js.member_or_null("contact_time", r.contact_time);  // undefined for a capture
  else
    js.member("contact_time", r.contact_time);
  write_energy(js, r.energy, r.solver.method);
  if (with_events) write_events(js, r.events);
  js.member("exit_velocity", r.exit_velocity).member("max_force", r.max_force).member("max_overlap", r.max_overlap);
  js.member("residual_overlap", r.residual_overlap).member("restitution", r.restitution);
  js.member_or_null("restitution_tangential", r.restitution_tangential);  // null when head-on
  js.key("solver").begin_object().member("events", r.solver.events).member("method", r.solver.method);
  js.member("rhs_evaluations", r.solver.rhs_evaluations).member("steps", r.solver.steps).end_object();
  if (std::isfinite(r.spin_out_i))
    js.key("spin_out").begin_array().number(r.spin_out_i).number(r.spin_out_j).end_array();
  js.member("stuck", r.stuck);
  if (velocity) js.member("velocity", *velocity);
  js.end_object();
}

void append_sweep_csv(std::string& out, double velocity, const model::CollisionResult& r, bool oblique) {
  char buf[11 * (kNumberChars + 1)];
  char* p = buf;
  const double cells[] = {velocity,    r.restitution,      r.contact_time, r.max_overlap,
                          r.max_force, r.residual_overlap, r.exit_velocity};
  for (std::size_t i = 0; i < std::size(cells); ++i) {
    const double x = cells[i];
    if (i == 2) *p++ = r.stuck ? '1' : '0', *p++ = ',';  // the stuck column sits between them
    if (std::isfinite(x))
      p = csv_number(p, x);
    else if (!(i == 2 && r.stuck))
      throw NonFiniteNumber(kSweepColumns[i < 2 ? i : i + 1].name);
    // else: the contact_time of a capture is undefined, an empty cell
    if (i + 1 < std::size(cells)) *p++ = ',';
  }
  if (oblique) {  // kTangentialSweepColumns: undefined only for a capture (an empty cell)
    const double more[] = {r.restitution_tangential, r.spin_out_i, r.spin_out_j};
    for (std::size_t j = 0; j < std::size(more); ++j) {
      *p++ = ',';
      if (std::isfinite(more[j]))
        p = csv_number(p, more[j]);
      else if (!r.stuck)
        throw NonFiniteNumber(kTangentialSweepColumns[j].name);
    }
  }
  *p++ = '\n';
  out.append(buf, p);
}

void abandon_non_finite(const std::string& where) {
  throw std::logic_error("internal error: the result holds a non-finite number at " + where +
                         "; the output is abandoned (an -o file is not written)");
}

}  // namespace luding::io
