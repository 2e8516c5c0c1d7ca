#pragma once
// The dt-aware fit (docs/fit.md "dt-aware fit"): a TARGET whose case has `dem` fits through the
// code's replay at the user's dt; the result adds what the continuum law predicts with the
// fitted parameters, the dt bias per target, and warnings when dt is too coarse for the data.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fit/dem_targets.hpp"
#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::io {

// Replaces the engine residuals of p by the replay (restitution) and the code's quasi-static
// routine (pull_off). contact_time targets and a free f0 for a code without f0 are refused
// (InputError). No-op without case.dem.
void use_dem_forward_model(const Target& t, fit::Problem& p);

// The replay of case.dem (v0 per datum, law per evaluation): what the fit and its plot run.
fit::DemForward dem_forward(const Case& c);

// Adds "dem": {…, "restitution": [...], "pull_off": [...]} to a fit result and appends the
// dt warnings to j["warnings"]; returns those warnings (for the stderr summary).
std::vector<std::string> add_dem_fit(const Target& t, const fit::FitResult& r, nlohmann::json& j);

}  // namespace luding::io
