#pragma once
// Material-aware bounds and physical sanity (docs/fit.md "Bounds" and "Warnings"): the
// Hertz-equivalent k1 of eq. (1), bounds derived from the bodies and the data when TARGET.json
// gives none, the Hertz prior on k1, and the checks that a fitted set can go into a DEM input.
#include <string>
#include <vector>

#include "fit/problem.hpp"

namespace luding::fit {

// Plausibility limits (docs/fit.md): DEM contact laws assume small overlaps.
inline constexpr double kMaxPlausibleOverlap = 0.05;  // δmax / R* at any target velocity
inline constexpr double kMinDemTimeStep = 1e-9;       // [s]
inline constexpr double kHertzFar = 10.0;             // k1 / k_H outside [1/10, 10]
// Default k1 box: the linear spring's overlap δ = v √(m*/k1) at the highest velocity between
// these fractions of R* (or δ = F/k1 at the largest preload force).
inline constexpr double kMinOverlapFraction = 1e-6, kMaxOverlapFraction = 0.1;

// eq. (1) at Material::hertz_velocity, else at the highest collision velocity; NaN without Y*,
// m*, R* or a velocity.
double hertz_k1(const Problem& p);

// Fills every free parameter without bounds (NaN lo/hi) from the bodies and the data, applies
// free.k1.hertz_factor, and adds the Hertz prior as one more residual. Throws
// std::invalid_argument ("free.k1: ...") when nothing gives a scale.
Problem resolve_bounds(Problem p);

// After the fit, at law: overlaps above kMaxPlausibleOverlap R*, a DEM time step below
// kMinDemTimeStep, k1 far from k_H. Each ends with what to change.
std::vector<std::string> sanity_warnings(const Problem& p, const model::LawParams& law, double dem_time_step);

// The Hertz prior: ln k1 measured as ln k_H with σ = ln f.
class HertzPrior : public Residual {
 public:
  HertzPrior(double k_hertz, double factor);
  double model(const model::LawParams& p) const override { return std::log(p.k1); }
};

}  // namespace luding::fit
