#pragma once
// Restitution etc. over many impact velocities, on every core, with the sticking windows located
// by bisection on the `stuck` flag (docs/cli.md `sweep`).
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "collide.hpp"
#include "pool.hpp"  // kMaxThreads, parallel_for: the one thread mechanism

namespace luding::engine {

// Points a worker of sweep_chunks computes and hands over at a time: 256 results (~70 KB) stay in
// its cache while the sink formats them, and the last chunks leave little imbalance.
inline constexpr std::size_t kChunkPoints = 256;
// How far ahead of the lowest unfinished chunk a worker may start one: bounds what an in-order
// sink holds back (kChunksAhead chunks) when one chunk is slow (its points stick).
inline constexpr std::size_t kChunksAhead = 64;

struct SweepOptions {
  unsigned threads = 0;          // 0: all cores (at most kMaxThreads)
  double window_rel_tol = 1e-9;  // sticking-window bounds, relative
  bool keep_events = false;
  bool windows = true;  // locate the sticking windows (a sweep with dem reports none)
  // A sweep over the impact angle (io's sweep.angles): point i runs at angle angles_deg[i] and
  // normal speed velocities[i]; empty: every point at the base scene's angle. No windows then.
  std::vector<double> angles_deg;
  // As chunks finish in order: points done so far; serialized, on any thread.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// What a sweep reports besides its points.
struct SweepSummary {
  std::vector<std::pair<double, double>> sticking_windows;
  // The collisions' own time: the longest any worker spent in collisions, plus the
  // sticking-window bisection; not the sinks' work (formatting, writing) between the chunks.
  double seconds = 0.0;
  long collisions = 0;  // grid points plus bisection steps
};

struct SweepResult : SweepSummary {
  std::vector<double> velocities;              // as given
  std::vector<model::CollisionResult> points;  // same order
};

// Receives the points [first, first + chunk.size()) of chunk `index` (first = index ·
// kChunkPoints) on a worker thread, as soon as they are computed: chunks arrive concurrently and
// in any order, a chunk at most kChunksAhead after the lowest one not yet handed back. An
// exception stops the sweep (the other workers finish their chunk) and is rethrown.
using ChunkSink =
    std::function<void(std::size_t index, std::size_t first, std::span<const model::CollisionResult> chunk)>;
// Consecutive points in index order, one call at a time (io's ordered writer calls it).
using BlockSink = std::function<void(std::size_t first, std::span<const model::CollisionResult> block)>;

inline std::size_t chunk_count(std::size_t points) { return (points + kChunkPoints - 1) / kChunkPoints; }

// The sweep without keeping its points: every worker computes a chunk, hands it to on_chunk and
// reuses its buffer; only one stuck flag per point is kept (the sticking-window search needs them).
SweepSummary sweep_chunks(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                          const SolverConfig& c, const SweepOptions& o, const ChunkSink& on_chunk);

// The whole sweep in memory (tests, small sweeps).
SweepResult sweep(const model::LawParams& p, const model::Scene& base, const std::vector<double>& velocities,
                  const SolverConfig& c, const SweepOptions& o = {});

}  // namespace luding::engine
