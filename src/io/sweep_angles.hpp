#pragma once
// `sweep.angles` (issue 22 item 5, docs/cli.md "sweep"): a sweep over the impact angle at one
// speed |v| (`sweep.speed`), the Maw–Barber–Fawcett presentation of oblique impacts. Each point
// runs at the normal speed |v| cos θ and the angle θ; the sweep itself is the velocity sweep's
// (engine::sweep_chunks with SweepOptions::angles_deg: threaded, streamed).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace luding::io {

struct AngleSweep {
  std::vector<double> angles_deg;  // θ from the normal, each in (0, 90)
  double speed = 0.0;              // |v| [m/s]
  std::vector<double> normal_speeds() const;  // |v| cos θ per angle
};

// `sweep` holding `angles` (a list, or {from, to, count}: linear, both ends included) and
// `speed`; InputError naming sweep.angles[i] / sweep.speed and the value.
AngleSweep parse_angle_sweep(const nlohmann::json& sweep, const std::string& path);

}  // namespace luding::io
