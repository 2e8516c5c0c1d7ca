#pragma once
// A fitted parameter set in the manual's form (docs/model.md §2): kp and kc as ratios to k1, with
// the standard deviations propagated from the covariance of the fitted coordinates.
#include <vector>

#include "fit/fit.hpp"

namespace luding::fit {

struct ManualValue {
  Param param;
  double value = NAN;
  double std = NAN;  // 0 for a parameter that was not fitted; NaN where undefined (x = 0 or no std)
};

// One entry per fittable parameter (fittable(), table order).
std::vector<ManualValue> manual_form(const FitResult& r);

}  // namespace luding::fit
