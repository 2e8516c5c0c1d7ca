#pragma once
// The `fit` result as JSON (interface.md "fit") and its plot: data with error bars against the
// fitted model, e(v) over the whole velocity range, pull-off vs preload, contact time vs velocity.
#include <nlohmann/json.hpp>
#include <string>

#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::cli {

nlohmann::json fit_json(const io::Target& t, const fit::FitResult& r, long max_evaluations, unsigned seed);

// Throws std::runtime_error when gnuplot fails (callers check io::gnuplot_available() first).
void plot_fit(const io::Target& t, const fit::FitResult& r, const std::string& file);

}  // namespace luding::cli
