#pragma once
// Restitution etc. over many impact velocities, on every core, with the sticking windows located
// by bisection on the `stuck` flag (interface.md `sweep`).
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "collide.hpp"

namespace luding::engine {

// Worker threads are capped: each costs a stack (8 MB of address space by default) and the
// collisions are independent, so more threads than this only waste memory.
inline constexpr unsigned kMaxThreads = 256;
// Points computed per block by sweep_blocks: every thread fills its part of one reused buffer of
// this many results per thread (~0.3 KB each), so a sweep's memory does not grow with its length.
inline constexpr std::size_t kBlockPerThread = 4096;

struct SweepOptions {
  unsigned threads = 0;          // 0: all cores (at most kMaxThreads)
  double window_rel_tol = 1e-9;  // sticking-window bounds, relative
  bool keep_events = false;
  std::function<void(std::size_t done, std::size_t total)> progress;  // after each block, calling thread
};

// What a sweep reports besides its points.
struct SweepSummary {
  std::vector<std::pair<double, double>> sticking_windows;
  double seconds = 0.0;  // wall time of the collisions (bisection included), not of the output
  long collisions = 0;   // grid points plus bisection steps
};

struct SweepResult : SweepSummary {
  std::vector<double> velocities;              // as given
  std::vector<model::CollisionResult> points;  // same order
};

// Receives consecutive points [first, first + block.size()) in index order, on the calling thread.
using BlockSink = std::function<void(std::size_t first, std::span<const model::CollisionResult> block)>;

// The sweep without keeping its points: each block is handed to on_block and its buffer reused;
// only one stuck flag per point is kept (the sticking-window search needs them).
SweepSummary sweep_blocks(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                          const SolverConfig& c, const SweepOptions& o, const BlockSink& on_block);

// The whole sweep in memory (tests, small sweeps).
SweepResult sweep(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                  const SolverConfig& c, const SweepOptions& o = {});

// Threads parallel_for will use for n tasks: 0 means all cores; throws std::invalid_argument
// above kMaxThreads.
unsigned worker_count(unsigned threads, std::size_t n);

// Runs task(i) for i in [0, n) on `threads` threads; the first exception is rethrown after all join.
// A thread that cannot be created ends the run with std::runtime_error after the others joined.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& task,
                  const std::function<void()>& after_each = {});

}  // namespace luding::engine
