#pragma once
// Restitution etc. over many impact velocities, on every core, with the sticking windows located
// by bisection on the `stuck` flag (interface.md `sweep`).
#include <functional>
#include <utility>
#include <vector>

#include "collide.hpp"

namespace luding::engine {

struct SweepOptions {
  unsigned threads = 0;            // 0: all cores
  double window_rel_tol = 1e-9;    // sticking-window bounds, relative
  bool keep_events = false;
  std::function<void(std::size_t done, std::size_t total)> progress;  // called under a lock
};

struct SweepResult {
  std::vector<double> velocities;               // as given
  std::vector<model::CollisionResult> points;   // same order
  std::vector<std::pair<double, double>> sticking_windows;
  double seconds = 0.0;                         // compute time of all collisions (bisection included)
  long collisions = 0;
};

SweepResult sweep(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                  const SolverConfig& c, const SweepOptions& o = {});

// Runs task(i) for i in [0, n) on `threads` threads; the first exception is rethrown after all join.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& task,
                  const std::function<void()>& after_each = {});

}  // namespace luding::engine
