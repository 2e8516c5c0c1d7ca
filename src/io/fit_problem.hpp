#pragma once
// TARGET.json → the fit problem (docs/fit.md): the case's law as base, one engine residual per
// datum, fixed ratios and eq. (10) damping following a fitted k1; and the optimizer settings.
#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::io {

fit::Problem build_problem(const Target& t);
fit::FitOptions fit_options(const OptimizerSettings& s);

}  // namespace luding::io
