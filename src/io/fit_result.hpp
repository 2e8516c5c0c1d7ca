#pragma once
// The `fit` result (docs/fit.md "Result"): the header echoes the FITTED case, then parameters,
// manual form, residuals, uncertainty, warnings, derived quantities, optimizer summary.
#include <nlohmann/json.hpp>
#include <string>

#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::io {

// The TARGET's case with the fitted law (what `configuration` echoes).
Case fitted_case(const Target& t, const fit::FitResult& r);
nlohmann::json fit_json(const Target& t, const fit::FitResult& r, long max_evaluations, unsigned seed);
// A short plain table for stderr: symbol, value, ± std, manual name (one line per free parameter).
std::string fit_table(const fit::FitResult& r);

}  // namespace luding::io
