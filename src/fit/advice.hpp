#pragma once
// What a poor fit means (docs/fit.md "Warnings"): residuals with a pattern along the abscissa
// (the law cannot follow the data's shape) or without one (the sigmas look too small).
#include <string>

#include "fit/problem.hpp"

namespace luding::fit {

// At the best point pt: per kind of data, sorted by abscissa, few sign changes of the residuals
// mean a systematic misfit; the text names the data and the change that would help.
std::string poor_fit_diagnosis(const Evaluator& e, const Point& pt, double reduced_chi2);

// The change that helps a parameter sitting on bound `at_lower` (fix it, widen, free another).
std::string bound_advice(Param q, bool at_lower, double lo, double hi);

}  // namespace luding::fit
