// append_sweep_point_json (result_stream.hpp): write_collision's text of a sweep point, from
// fixed pieces (tests/io/test_output_format.cpp compares the two byte for byte).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

#include "number_format.hpp"
#include "result_stream.hpp"
#include "results.hpp"

namespace luding::io {

namespace {
// The fixed text of a sweep point's JSON, as write_collision lays it out inside "points" (the
// point at level 2, its members at 3, those of energy / capture / solver / spin_out at 4).
#define LUDING_M3 "\n      \""
#define LUDING_M4 "\n        \""
constexpr std::size_t kPointChars = 4096;  // the longest point: capture, the Verlet note, spin_out

template <std::size_t N>
char* put(char* p, const char (&text)[N]) {
  std::memcpy(p, text, N - 1);
  return p + N - 1;
}
char* put(char* p, std::string_view s) {
  std::memcpy(p, s.data(), s.size());
  return p + s.size();
}

// A name written as a JSON string without escapes, or false (the general writer escapes it).
constexpr bool plain_name(std::string_view s) {
  return s.size() < 256 && std::all_of(s.begin(), s.end(), [](char c) {
           return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20;
         });
}

// The numbers a point needs finite (contact_time and restitution_tangential may be null).
bool numbers_finite(const model::CollisionResult& r, double velocity) {
  const model::Energy& e = r.energy;
  bool ok = std::isfinite(velocity) && std::isfinite(r.exit_velocity) && std::isfinite(r.max_force) &&
            std::isfinite(r.max_overlap) && std::isfinite(r.residual_overlap) && std::isfinite(r.restitution) &&
            std::isfinite(e.friction) && std::isfinite(e.impact) && std::isfinite(e.left) && std::isfinite(e.plastic) &&
            std::isfinite(e.rebound) && std::isfinite(e.viscous);
  if (!r.stuck) ok = ok && std::isfinite(r.contact_time);
  if (r.stuck)
    ok = ok && (r.orbit ? std::isfinite(r.orbit_high) && std::isfinite(r.orbit_low) : std::isfinite(r.rest_overlap));
  if (std::isfinite(r.spin_out_i)) ok = ok && std::isfinite(r.spin_out_j);
  return ok;
}

static_assert(plain_name(kVerletEnergyNote));

char* number_or_null(char* p, double x) { return std::isfinite(x) ? json_number(p, x) : put(p, "null"); }

char* capture(char* p, const model::CollisionResult& r) {
  p = put(p, LUDING_M3 "capture\": {");
  if (r.orbit) {
    p = put(p, LUDING_M4 "kind\": \"orbit\"," LUDING_M4 "overlap_high\": ");
    p = put(json_number(p, r.orbit_high), "," LUDING_M4 "overlap_low\": ");
    p = json_number(p, r.orbit_low);
  } else {
    p = put(p, LUDING_M4 "kind\": \"rest\"," LUDING_M4 "rest_overlap\": ");
    p = json_number(p, r.rest_overlap);
  }
  return put(p, "\n      },");
}

char* energy(char* p, const model::Energy& e, bool verlet) {
  p = put(p, LUDING_M3 "energy\": {" LUDING_M4 "friction\": ");
  p = put(json_number(p, e.friction), "," LUDING_M4 "impact\": ");
  p = put(json_number(p, e.impact), "," LUDING_M4 "left\": ");
  p = json_number(p, e.left);
  if (verlet) p = put(put(put(p, "," LUDING_M4 "note\": \""), std::string_view(kVerletEnergyNote)), "\"");
  p = put(p, "," LUDING_M4 "plastic\": ");
  p = put(json_number(p, e.plastic), "," LUDING_M4 "rebound\": ");
  p = put(json_number(p, e.rebound), "," LUDING_M4 "viscous\": ");
  return put(json_number(p, e.viscous), "\n      },");
}

char* solver(char* p, const model::SolverStats& s) {
  p = put(integer_text(put(p, LUDING_M3 "solver\": {" LUDING_M4 "events\": "), s.events), "," LUDING_M4 "method\": \"");
  p = put(put(p, std::string_view(s.method)), "\"," LUDING_M4 "rhs_evaluations\": ");
  p = put(integer_text(p, s.rhs_evaluations), "," LUDING_M4 "steps\": ");
  return put(integer_text(p, s.steps), "\n      },");
}
}  // namespace

// write_collision's text of a point without events at level 2 of "points", in one append; false
// (nothing written) when the general writer must do it: a number that is not finite where one
// is needed (it names the field) or a name to escape.
bool append_sweep_point_json(std::string& out, const model::CollisionResult& r, double velocity, bool first) {
  if (!numbers_finite(r, velocity) || !plain_name(r.solver.method)) return false;
  char buf[kPointChars];
  char* p = first ? put(buf, "\n    {") : put(buf, ",\n    {");
  if (r.stuck) p = capture(p, r);
  p = put(number_or_null(put(p, LUDING_M3 "contact_time\": "), r.contact_time), ",");
  p = energy(p, r.energy, std::string_view(r.solver.method) == "verlet");
  p = put(json_number(put(p, LUDING_M3 "exit_velocity\": "), r.exit_velocity), ",");
  p = put(json_number(put(p, LUDING_M3 "max_force\": "), r.max_force), ",");
  p = put(json_number(put(p, LUDING_M3 "max_overlap\": "), r.max_overlap), ",");
  p = put(json_number(put(p, LUDING_M3 "residual_overlap\": "), r.residual_overlap), ",");
  p = put(json_number(put(p, LUDING_M3 "restitution\": "), r.restitution), ",");
  p = put(number_or_null(put(p, LUDING_M3 "restitution_tangential\": "), r.restitution_tangential), ",");
  p = solver(p, r.solver);
  if (std::isfinite(r.spin_out_i)) {
    p = put(json_number(put(p, LUDING_M3 "spin_out\": [\n        "), r.spin_out_i), ",\n        ");
    p = put(json_number(p, r.spin_out_j), "\n      ],");
  }
  p = put(put(p, LUDING_M3 "stuck\": "), r.stuck ? std::string_view("true") : std::string_view("false"));
  p = put(json_number(put(p, "," LUDING_M3 "velocity\": "), velocity), "\n    }");
  out.append(buf, p);
  return true;
}
#undef LUDING_M3
#undef LUDING_M4

}  // namespace luding::io
