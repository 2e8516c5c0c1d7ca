#pragma once
// The `fit` plot: data with error bars against the fitted model, e(v) over the whole velocity
// range, pull-off vs preload, contact time vs velocity, with oblique data e_t and the rebound
// angle vs impact angle (io/fit_plot_oblique.hpp) (SI-prefixed axes, the TARGET's
// description as title), then the normalised residuals (model − data)/σ of every datum with a
// box of the fitted values ± their 1σ intervals (and kind) and χ²/dof.
#include <string>

#include "fit/fit.hpp"
#include "io/target.hpp"

namespace luding::io {

// Throws std::runtime_error when gnuplot fails (callers check gnuplot_available() first).
void plot_fit(const Target& t, const fit::FitResult& r, const std::string& file);

}  // namespace luding::io
