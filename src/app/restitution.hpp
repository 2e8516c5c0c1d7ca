#pragma once
// restitution(case, velocities) for the Python module (docs/python.md): e per velocity through
// engine::collide (with `dem`, the code's replay), no JSON result. Its keywords are the command
// table's shared options (threads, method, rel_tol, abs_tol).
#include <vector>

#include "app/command.hpp"

namespace luding::app {

// `r.doc` the case; on r.values' threads (0: all cores). Stuck impacts give 0.
std::vector<double> restitution(const Request& r, const std::vector<double>& velocities);

}  // namespace luding::app
