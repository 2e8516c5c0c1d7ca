#pragma once
// The oblique panels of the `fit` plot (io/fit_plot_oblique.cpp): e_t (and e_n) and the rebound
// angle of the centres against the impact angle, data with 1σ bars and the fitted model at each
// impact speed of the data; none without oblique data.
#include <vector>

#include "fit/fit.hpp"
#include "io/target.hpp"
#include "plot.hpp"

namespace luding::io {

std::vector<Plot> oblique_fit_panels(const Target& t, const fit::FitResult& r);

}  // namespace luding::io
