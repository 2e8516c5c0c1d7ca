#pragma once
// The plots of `collide`, `curve` and `sweep` (gnuplot through io/plot): each branch in its own
// colour.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "engine/curve.hpp"
#include "model/collision.hpp"

namespace luding::io {

// The collision's force–overlap loop and δ(t), events marked.
void plot_collision(const model::CollisionResult& r, const std::string& title, const std::string& file);
// The curve's force–overlap segments by branch, vertices marked.
void plot_curve(const engine::Curve& curve, const std::string& title, const std::string& file);
// e(v) of a sweep (sorted by v), the sticking windows shaded.
void plot_sweep(const std::vector<double>& v, const std::vector<double>& e,
                const std::vector<std::pair<double, double>>& windows, const std::string& title,
                const std::string& file);

// An angle sweep (sweep.angles, io/angle_plot.cpp): e_t and e_n, and the rebound angle, against
// the impact angle (the Maw–Barber–Fawcett presentation); NaN (a capture) leaves a gap.
struct AnglePoint {
  double restitution = NAN, restitution_tangential = NAN, rebound_angle_deg = NAN;
};
void plot_angle_sweep(const std::vector<double>& angle_deg, const std::vector<AnglePoint>& points,
                      const std::string& title, const std::string& file);

}  // namespace luding::io
