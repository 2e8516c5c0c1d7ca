// append_sweep_point_json (result_stream.hpp): write_collision's text of a sweep point, from
// fixed pieces (tests/io/test_output_format.cpp compares the two byte for byte).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string_view>

#include "number_format.hpp"
#include "result_fields.hpp"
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
template <std::size_t N>
char* put(char* p, const std::array<char, N>& piece) {
  std::memcpy(p, piece.data(), N);
  return p + N;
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

// numbers_finite's visitor: the scalar rows of a sweep point; a row that may be null needs nothing.
struct FiniteCheck {
  const model::CollisionResult& r;
  bool& ok;
  template <std::size_t I>
  void number(Row<I>, double x) {
    if constexpr (Row<I>::field.null == FieldNull::never)
      ok = ok && std::isfinite(x);
    else if constexpr (Row<I>::field.null == FieldNull::when_stuck)
      ok = ok && (std::isfinite(x) || r.stuck);
  }
  template <std::size_t I>
  void group(Row<I>) {}
};

// The numbers a point needs finite: the field table's rows that may not be null, and the groups'.
bool numbers_finite(const model::CollisionResult& r, double velocity) {
  const model::Energy& e = r.energy;
  bool ok = std::isfinite(velocity) && std::isfinite(e.friction) && std::isfinite(e.impact) && std::isfinite(e.left) &&
            std::isfinite(e.plastic) && std::isfinite(e.rebound) && std::isfinite(e.viscous);
  visit_result(r, {false, true, false}, FiniteCheck{r, ok});
  if (r.stuck)
    ok = ok && (r.orbit ? std::isfinite(r.orbit_high) && std::isfinite(r.orbit_low) : std::isfinite(r.rest_overlap));
  if (std::isfinite(r.spin_out_i)) ok = ok && std::isfinite(r.spin_out_j);
  return ok;
}

static_assert(plain_name(kVerletEnergyNote));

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
  return put(p, "\n      }");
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
  return put(json_number(p, e.viscous), "\n      }");
}

char* solver(char* p, const model::SolverStats& s) {
  p = put(integer_text(put(p, LUDING_M3 "solver\": {" LUDING_M4 "events\": "), s.events), "," LUDING_M4 "method\": \"");
  p = put(put(p, std::string_view(s.method)), "\"," LUDING_M4 "rhs_evaluations\": ");
  p = put(integer_text(p, s.rhs_evaluations), "," LUDING_M4 "steps\": ");
  return put(integer_text(p, s.steps), "\n      }");
}

// The separation group's object (its key already written): kSeparationFields in key order.
char* separation(char* p, const model::CollisionResult& r) {
  p = put(p, "{");
  for (std::size_t i = 0; i < std::size(kSeparationFields); ++i) {
    const ResultField& s = kSeparationFields[i];
    p = put(p, i == 0 ? std::string_view(LUDING_M4) : std::string_view("," LUDING_M4));
    p = put(put(p, std::string_view(s.key)), "\": ");
    p = json_number(p, s.get(r));
  }
  return put(p, "\n      }");
}

// The separator, key and colon of row I as one constant piece (",\n      \"max_force\": "): one
// fixed-size copy per member, as the hand-written sequence had.
template <std::size_t I>
inline constexpr auto kMemberPiece = [] {
  constexpr std::string_view open = "," LUDING_M3, key = Row<I>::field.key, close = "\": ";
  std::array<char, open.size() + key.size() + close.size()> piece{};
  std::copy(close.begin(), close.end(),
            std::copy(key.begin(), key.end(), std::copy(open.begin(), open.end(), piece.begin())));
  return piece;
}();

// The visitor of the field table (io/result_fields.hpp): each member after a separator (the
// point's first one becomes its '{'). Each row is a type here, so its piece, its group and
// whether it may be null are constants: no switch and no key length left per point.
struct PointWriter {
  const model::CollisionResult& r;
  double velocity;
  char* p;
  // numbers_finite let through non-finite values only in the rows that may be null: those
  // write null inline (json_number would too, after a call), the others call json_number.
  template <std::size_t I>
  [[gnu::always_inline]] void number(Row<I>, double x) {
    if constexpr (Row<I>::field.null == FieldNull::never)
      p = json_number(put(p, kMemberPiece<I>), x);
    else
      p = std::isfinite(x) ? json_number(put(p, kMemberPiece<I>), x) : put(put(p, kMemberPiece<I>), "null");
  }
  template <std::size_t I>
  [[gnu::always_inline]] void group(Row<I>) {
    constexpr FieldGroup g = Row<I>::field.group;
    if constexpr (g == FieldGroup::capture) {
      p = capture(put(p, ","), r);  // the group writers put their own key
    } else if constexpr (g == FieldGroup::energy) {
      p = energy(put(p, ","), r.energy, std::string_view(r.solver.method) == "verlet");
    } else if constexpr (g == FieldGroup::solver) {
      p = solver(put(p, ","), r.solver);
    } else if constexpr (g == FieldGroup::separation) {
      p = separation(put(p, kMemberPiece<I>), r);
    } else if constexpr (g == FieldGroup::spin_out) {
      p = put(json_number(put(put(p, kMemberPiece<I>), "[\n        "), unsigned_zero(r.spin_out_i)), ",\n        ");
      p = put(json_number(p, unsigned_zero(r.spin_out_j)), "\n      ]");
    } else if constexpr (g == FieldGroup::stuck) {
      p = r.stuck ? put(put(p, kMemberPiece<I>), "true") : put(put(p, kMemberPiece<I>), "false");
    } else if constexpr (g == FieldGroup::velocity) {
      p = json_number(put(p, kMemberPiece<I>), velocity);
    } else {
      static_assert(g == FieldGroup::events || g == FieldGroup::angle, "a group row the point does not write");
    }
  }
};
}  // namespace

// write_collision's text of a point without events at level 2 of "points", in one append; false
// (nothing written) when the general writer must do it: a number that is not finite where one
// is needed (it names the field) or a name to escape.
bool append_sweep_point_json(std::string& out, const model::CollisionResult& r, double velocity, bool first) {
  if (!numbers_finite(r, velocity) || !plain_name(r.solver.method)) return false;
  char buf[kPointChars];
  char* open = first ? put(buf, "\n    ") : put(buf, ",\n    ");
  PointWriter w{r, velocity, open};
  visit_result(r, {false, true, false}, w);
  *open = '{';  // the first member's separator (there is always one: contact_time)
  char* p = put(w.p, "\n    }");
  out.append(buf, p);
  return true;
}
#undef LUDING_M3
#undef LUDING_M4

}  // namespace luding::io
