#pragma once
// The columns of every CSV output, with their SI units: the one place a header is spelled, for
// the writers of results.cpp and the streaming writers alike. Dimensionless columns have unit "".
#include <span>
#include <string>

#include "result_fields.hpp"

namespace luding::io {

struct Column {
  const char* name;
  const char* unit;
};

// `curve --csv`: one row per vertex (or per dense point).
inline constexpr Column kCurveColumns[] = {
    {"overlap", "m"}, {"force", "N"}, {"f_hys", "N"}, {"branch", ""}, {"kind", ""}};
// `collide --csv`: the recorded trajectory.
inline constexpr Column kTrajectoryColumns[] = {
    {"t", "s"}, {"overlap", "m"}, {"rate", "m/s"}, {"force", "N"}, {"branch", ""}};
// Oblique impacts: appended to kTrajectoryColumns (model::TangentialSample: the spring
// elongation ξ of eq. 12, the contact-point velocity u, the tangential force F_t).
inline constexpr Column kTangentialTrajectoryColumns[] = {
    {"tangential_displacement", "m"}, {"tangential_velocity", "m/s"}, {"tangential_force", "N"}};
// `sweep --csv`: one row per velocity; contact_time is empty when the pair sticks. The result's
// cells and their units come from the field table (io/result_fields.hpp).
constexpr Column column_of(const CsvCell& c) { return {c.name, c.unit}; }
inline constexpr Column kSweepColumns[] = {{"velocity", "m/s"},
                                           column_of(kSweepCsvCells[0]),
                                           {"stuck", ""},
                                           column_of(kSweepCsvCells[1]),
                                           column_of(kSweepCsvCells[2]),
                                           column_of(kSweepCsvCells[3]),
                                           column_of(kSweepCsvCells[4]),
                                           column_of(kSweepCsvCells[5])};

// Oblique impacts: appended to kSweepColumns (empty when the pair sticks).
inline constexpr Column kTangentialSweepColumns[] = {column_of(kTangentialSweepCsvCells[0]),
                                                     column_of(kTangentialSweepCsvCells[1]),
                                                     column_of(kTangentialSweepCsvCells[2])};

// "overlap [m],force [N],...,branch\n"; `more` (may be empty) continues the row.
inline std::string csv_header(std::span<const Column> columns, std::span<const Column> more = {}) {
  std::string s;
  for (std::span<const Column> part : {columns, more}) {
    for (const Column& c : part) {
      if (!s.empty()) s += ',';
      s += c.name;
      if (*c.unit) s += std::string(" [") + c.unit + "]";
    }
  }
  return s + "\n";
}

}  // namespace luding::io
