#pragma once
// What a poor fit means (docs/fit.md "Warnings"): residuals with a pattern along the abscissa
// (the law cannot follow the data's shape) or without one (the sigmas look too small).
#include <cmath>
#include <string>

#include "fit/problem.hpp"

namespace luding::fit {

// At the best point pt: per kind of data, sorted by abscissa, few sign changes of the residuals
// mean a systematic misfit; the text names the data and the change that would help.
std::string poor_fit_diagnosis(const Evaluator& e, const Point& pt, double reduced_chi2);

// A fitted parameter on one of its bounds.
struct BoundContext {
  Param param = Param::k1;
  bool at_lower = true;
  double lo = NAN, hi = NAN, value = NAN;
  double k1 = NAN;       // the fitted k1 (ratios kp/k1, kc/k1)
  double k_hertz = NAN;  // eq. (1) for the bodies (NaN: no material): k1 is judged against it
  bool derived = false;  // the bound came from the bodies and the data, not the user
};

// What the data ask for in physical words, and the change that helps (fix it, widen it — never
// further from the material's k_H —, or check the units).
std::string bound_advice(const BoundContext& b);

}  // namespace luding::fit
