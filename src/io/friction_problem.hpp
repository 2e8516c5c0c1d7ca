#pragma once
// The friction calibration's residuals (docs/fit.md "Friction calibration"): one fit::ObliqueTarget
// per oblique datum, on engine::collide with the case's solver and kinematics; with case.dem also
// its continuum twin for the continuum stage (fit/multifidelity.hpp), as io/dem_fit.cpp does.
#include <string>

#include "fit/problem.hpp"
#include "io/target.hpp"

namespace luding::io {

void add_oblique_residuals(const Target& t, fit::Problem& p);

// The fitted tangential law in a case (c.law holds it): the scene's μ, k_t, γ_t and the echoed
// coefficientFriction, and coeffFrictionStiffness / FrictionViscosity where they differ from
// `before` (the case as given) or the case gave them.
void apply_tangential(Case& c, const model::LawParams& before);

// A friction fit whose k_t/k1 or γ_t/γ_n differs from 1: `ludingcal export` writes LIGGGHTS
// `tangential history` (k_t = k1, γ_t = γ_n), so the result says to paste tan_luding's ratio
// properties instead (docs/fit.md "Friction calibration"). "" otherwise.
std::string tangential_export_warning(const Target& t, const model::LawParams& fitted);

}  // namespace luding::io
