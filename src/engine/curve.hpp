#pragma once
// Quasi-static force–overlap curve along a prescribed overlap path (interface.md `curve`).
// The walker stops at every switching level of the branch it moves on (model/switching.hpp,
// the same table the dynamic engines use) and at every path turning point, so linear
// interpolation between consecutive vertices is the exact curve.
#include <functional>
#include <vector>

#include "dem/dialect.hpp"

#include "model/branch.hpp"
#include "model/params.hpp"

namespace luding::engine {

enum class VertexKind { start, branch_change, turning_point, end };
const char* vertex_kind_name(VertexKind k);

struct Vertex {
  double overlap = 0.0;
  double force = 0.0;  // total quasi-static normal force: f_hys + f0 in contact, eq. (8) outside
  double f_hys = 0.0;
  double delta_max = 0.0;                           // committed history after the vertex
  model::Branch branch = model::Branch::separated;  // branch the curve continues on
  VertexKind kind = VertexKind::branch_change;
};

struct Curve {
  std::vector<Vertex> vertices;
  std::vector<Vertex> points;  // dense points (linear interpolation between vertices)
};

// points_per_interval > 1 adds that many evenly spaced points per vertex interval.
Curve quasi_static_curve(const model::LawParams& p, const std::vector<double>& path, int points_per_interval = 0);

// The fixed-step path of a DEM code (docs/dialects.md "How to replay", `curve` with
// dem.path_step): the code's routine once per step along each leg of the path, at δ' = 0, with
// the history committed after every call as the code does. Each leg [a, b] takes
// n = max(1, round(|b − a|/step)) equal steps. Points go to `sink` in order; none is kept.
struct DemPoint {
  double overlap = 0.0, force = 0.0, delta_max = 0.0;
};
inline constexpr double kMaxDemCurveCalls = 1e7;
double dem_curve_calls(const std::vector<double>& path, double step);
void dem_curve(const dem::Params& p, const std::vector<double>& path, double step,
               const std::function<void(const DemPoint&)>& sink);

}  // namespace luding::engine
