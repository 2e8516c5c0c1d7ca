#pragma once
// Oblique DEM replays (docs/dialects.md "Oblique replays"): the velocity-Verlet codes
// (replay_oblique_vv.cpp). The result's restitution and restitution_tangential are in the frame
// of the first contact normal (model::frame_outcome), `separation` in the frame at separation.
#include "collide.hpp"
#include "dem/oblique.hpp"
#include "model/collision.hpp"

namespace luding::engine {

// One oblique replay of a velocity-Verlet code (o.s.law.code: mercurydpm, liggghts-*,
// aspherix). Throws std::invalid_argument for a setup that cannot run or another code.
model::CollisionResult replay_oblique_vv(const dem::ObliqueSetup& o);

// The oblique method dem:<code> of collide_dem: the setup of dem_setup, v_t = v0 tan θ, the
// tangential law of c.oblique with p's k1 and γn; `phases` start offsets as replay_phases_result
// (the mean of e_n, e_t and the rebound angle).
model::CollisionResult collide_dem_oblique_vv(const model::LawParams& p, const model::Scene& s, const DemConfig& c);

}  // namespace luding::engine
