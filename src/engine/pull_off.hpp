#pragma once
// Quasi-static pull-off force (model.md eq. 5): load to a preload, unload to separation; the
// most negative total normal force on the way out is f0 − kc δmin(δmax).
#include <cmath>

#include "model/params.hpp"

namespace luding::engine {

struct Preload {
  double force = NAN;    // total normal force at the end of loading [N] (> f0), or
  double overlap = NAN;  // the overlap reached [m] (> 0); exactly one of the two is set
};

// Overlap at the end of the load (inverse of the loading line, or of the kp line beyond δ*).
double preload_overlap(const model::LawParams& p, const Preload& load);

// Most negative total normal force [N] (≤ 0) while unloading from the preload to separation.
double pull_off(const model::LawParams& p, const Preload& load);

}  // namespace luding::engine
