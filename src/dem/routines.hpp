#pragma once
// The per-code force routines behind dem::contact_force (one function per code, as read in its
// source; file:line in each definition and in docs/dialects.md).
#include "dialect.hpp"

namespace luding::dem::detail {

Force mercury(const Params& p, const State& s, double delta, double delta_dot);
Force liggghts_luding(const Params& p, const State& s, double delta, double delta_dot);
Force liggghts_hysteresis(const Params& p, const State& s, double delta, double delta_dot);
Force liggghts_304(const Params& p, const State& s, double delta, double delta_dot);
Force aspherix(const Params& p, const State& s, double delta, double delta_dot);
Force yade(const Params& p, const State& s, double delta, double delta_dot);
Force woo(const Params& p, const State& s, double delta, double delta_dot);

// Branch of a point on the un/reloading line: the kp line beyond δ*, loading at a new peak.
model::Branch line_branch(double delta, double delta_max, double ds, bool peak);
model::Branch adhesive_branch(const Params& p);  // −kc δ (kc > 0) or the force-free dent

}  // namespace luding::dem::detail
