#pragma once
// The `dem` section of CASE.json (docs/cli.md "dem"): which DEM code to replay, at which step.
// Parsed by io/dem.cpp; the replay itself is dem/replay.hpp.
#include "dem/dialect.hpp"
#include "dem/oblique.hpp"

namespace luding::io {

struct DemSection {
  bool on = false;
  dem::Code code = dem::Code::mercurydpm;
  double dt = 0.0;                // [s]; 0: from steps_per_period
  double steps_per_period = 0.0;  // N, dt = π √(m*/kp)/N
  double start_gap = 0.0;         // [m]
  bool average = false;           // phase: "average"
  int phases = 16;
  double path_step = 0.0;                     // curve [m]; 0: not given
  model::AdhesiveReset reset = dem::traits(dem::Code::aspherix).reset;  // aspherix: documented default (docs/dialects.md)
  bool limit_force = dem::kLimitForceDefault;  // liggghts-luding / aspherix: the codes' default
  dem::ObliqueLaw oblique;  // dem.tangential and the tan_luding ratios (io/dem_oblique.cpp)
};

}  // namespace luding::io
