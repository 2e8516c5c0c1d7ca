#pragma once
// The friction calibration's residuals (docs/fit.md "Friction calibration"): one fit::ObliqueTarget
// per oblique datum, on engine::collide with the case's solver and kinematics; with case.dem also
// its continuum twin for the continuum stage (fit/multifidelity.hpp), as io/dem_fit.cpp does.
#include "fit/problem.hpp"
#include "io/target.hpp"

namespace luding::io {

void add_oblique_residuals(const Target& t, fit::Problem& p);

}  // namespace luding::io
