#pragma once
// The `fit` plot: data with error bars against the fitted model, e(v) over the whole velocity
// range, pull-off vs preload, contact time vs velocity; the TARGET's description as title.
#include <string>

#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::io {

// Throws std::runtime_error when gnuplot fails (callers check gnuplot_available() first).
void plot_fit(const Target& t, const fit::FitResult& r, const std::string& file);

}  // namespace luding::io
