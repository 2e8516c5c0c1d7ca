#pragma once
// Branch helpers shared by the per-code force routines (liggghts.hpp, others.hpp). Their own
// header so that routines.hpp includes the routines and no routine header includes it back.
#include "dialect.hpp"

namespace luding::dem::detail {

// Branch of a point on the un/reloading line: the kp line beyond δ*, loading at a new peak.
inline model::Branch line_branch(double delta, double delta_max, double ds, bool peak) {
  if (delta_max >= ds && delta > ds) return model::Branch::plastic_limit;
  return peak ? model::Branch::loading : model::Branch::unloading;
}

// −kc δ (kc > 0) or the force-free dent.
inline model::Branch adhesive_branch(const Params& p) {
  return p.kc > 0.0 ? model::Branch::adhesive : model::Branch::free;
}

}  // namespace luding::dem::detail
