#pragma once
// The per-code force routines behind dem::contact_force (one function per code, as read in its
// source; file:line in each definition and in docs/dialects.md). Inline, in liggghts.hpp and
// others.hpp, so that the replay's step loop (replay.cpp) compiles each code's routine into it.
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

#include "liggghts.hpp"
#include "others.hpp"
