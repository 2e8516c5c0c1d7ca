#pragma once
// The plots of the case commands (gnuplot through io/plot): each branch in its own colour.
#include <string>

#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "model/collision.hpp"

namespace luding::io {

// F(δ) along the path, vertices marked.
void plot_curve(const engine::Curve& curve, const std::string& title, const std::string& file);
// The collision's force–overlap loop and δ(t), events marked.
void plot_collision(const model::CollisionResult& r, const std::string& title, const std::string& file);
// e(v) on a log velocity axis, sticking windows shaded.
void plot_sweep(const engine::SweepResult& r, const std::string& title, const std::string& file);

}  // namespace luding::io
