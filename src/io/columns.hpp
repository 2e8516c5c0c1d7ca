#pragma once
// The columns of every CSV output, with their SI units: the one place a header is spelled, for
// the writers of results.cpp and the streaming writers alike. Dimensionless columns have unit "".
#include <span>
#include <string>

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
// `sweep --csv`: one row per velocity; contact_time is empty when the pair sticks.
inline constexpr Column kSweepColumns[] = {
    {"velocity", "m/s"}, {"restitution", ""},   {"stuck", ""},           {"contact_time", "s"},
    {"max_overlap", "m"}, {"max_force", "N"},   {"residual_overlap", "m"}, {"exit_velocity", "m/s"}};

// "overlap [m],force [N],...,branch\n".
inline std::string csv_header(std::span<const Column> columns) {
  std::string s;
  for (const Column& c : columns) {
    if (!s.empty()) s += ',';
    s += c.name;
    if (*c.unit) s += std::string(" [") + c.unit + "]";
  }
  return s + "\n";
}

}  // namespace luding::io
