#pragma once
// The plot of `collide` (gnuplot through io/plot): each branch in its own colour.
#include <string>

#include "model/collision.hpp"

namespace luding::io {

// The collision's force–overlap loop and δ(t), events marked.
void plot_collision(const model::CollisionResult& r, const std::string& title, const std::string& file);

}  // namespace luding::io
