// stream_sweep and stream_curve (result_stream.hpp): the layout of nlohmann's dump(2) of the
// result document, written member by member.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <utility>
#include <vector>

#include "dem.hpp"
#include "number_format.hpp"
#include "result_stream.hpp"

namespace luding::io {

namespace {
// A non-finite number in the head (a small nlohmann block, dumped as null) is refused unless its
// key is documented as nullable (docs/cli.md: m_eff without densities).
void check_head(const nlohmann::json& head) {
  std::vector<std::pair<const nlohmann::json*, std::string>> todo{{&head, ""}};
  while (!todo.empty()) {
    auto [v, path] = todo.back();
    todo.pop_back();
    if (v->is_object()) {
      for (auto it = v->begin(); it != v->end(); ++it)
        if (!(it.key() == "m_eff" && it->is_number_float()))
          todo.emplace_back(&it.value(), path.empty() ? it.key() : path + "." + it.key());
    } else if (v->is_array()) {
      for (std::size_t i = 0; i < v->size(); ++i) todo.emplace_back(&(*v)[i], path + "[" + std::to_string(i) + "]");
    } else if (v->is_number_float() && !std::isfinite(v->get<double>())) {
      abandon_non_finite(path);
    }
  }
}

// The head members (all sort before "points"), leaving the top object open.
void write_head(std::string& text, const nlohmann::json& head) {
  check_head(head);
  JsonStream js(text);
  js.begin_object();
  for (const auto& [k, v] : head.items()) js.key(k).value(v);
}

// Each element of an array member of the top object sits at level 2 (four spaces).
void element_prefix(std::string& text, std::size_t index) { text += index ? ",\n    " : "\n    "; }
void close_array(std::string& text, std::size_t count) { text += count ? "\n  ]" : "]"; }

std::string element_path(const char* array, std::size_t index, const char* inside) {
  return std::string(array) + "[" + std::to_string(index) + "]." + inside;
}

void write_tail(std::string& text, const engine::SweepSummary& s) {
  try {
    text += ",\n  \"sticking_windows\": ";
    JsonStream w(text, 1);
    w.begin_array();
    for (const auto& [a, b] : s.sticking_windows) w.begin_array().number(a).number(b).end_array();
    w.end_array();
  } catch (const NonFiniteNumber& e) {
    abandon_non_finite(std::string("sticking_windows") + e.what());
  }
  text += ",\n  \"timing\": ";
  JsonStream t(text, 1);
  t.begin_object().member("collisions", s.collisions).member("seconds", s.seconds).end_object();
  text += "\n}\n";
}

// Vertex as io/results.cpp vertex_json: kind and delta_max only on vertices, not dense points.
void write_vertex(JsonStream& js, const engine::Vertex& v, bool with_kind) {
  js.begin_object().member("branch", model::branch_name(v.branch));
  if (with_kind) js.member("delta_max", v.delta_max);
  js.member("f_hys", v.f_hys).member("force", v.force);
  if (with_kind) js.member("kind", engine::vertex_kind_name(v.kind));
  js.member("overlap", v.overlap).end_object();
}

void write_vertices(std::string& text, const char* name, const std::vector<engine::Vertex>& rows, bool with_kind,
                    Output& out) {
  text += ",\n  \"";
  text += name;
  text += "\": [";
  JsonStream js(text, 2);  // back at its top level after each vertex
  for (std::size_t i = 0; i < rows.size(); ++i) {
    element_prefix(text, i);
    try {
      write_vertex(js, rows[i], with_kind);
    } catch (const NonFiniteNumber& e) {
      abandon_non_finite(element_path(name, i, e.what()));
    }
    if (text.size() > (1u << 20)) out.write(text), text.clear();
  }
  close_array(text, rows.size());
}

// Points [from, to) of a block (the first at index `first` of the sweep) appended to t.
void format_points(std::string& t, const SweepRequest& q, bool csv, std::size_t first,
                   std::span<const model::CollisionResult> block, std::size_t from, std::size_t to) {
  JsonStream js(t, 2);  // back at its top level after each point
  for (std::size_t i = from; i < to; ++i) {
    const std::size_t k = first + i;
    try {
      if (q.dem && !q.options.angles_deg.empty()) {  // an angle sweep of a replay: the angle columns
        if (csv) {
          append_angle_sweep_csv(t, q.options.angles_deg[k], q.velocities[k], block[i]);
        } else {
          element_prefix(t, k);
          nlohmann::json j = dem_point_json(*q.dem, block[i], q.velocities[k]);
          j["angle_deg"] = q.options.angles_deg[k];
          js.value(j);
        }
        continue;
      }
      if (q.dem) {
        if (csv) {
          append_dem_sweep_csv(t, q.velocities[k], block[i], !q.scene.head_on());
        } else {
          element_prefix(t, k);
          js.value(dem_point_json(*q.dem, block[i], q.velocities[k]));
        }
        continue;
      }
      if (!q.options.angles_deg.empty()) {  // sweep.angles: every point with its angle, the general writer
        if (csv) {
          append_angle_sweep_csv(t, q.options.angles_deg[k], q.velocities[k], block[i]);
        } else {
          element_prefix(t, k);
          write_collision(js, block[i], q.options.keep_events, &q.velocities[k], &q.options.angles_deg[k]);
        }
        continue;
      }
      if (csv) {
        append_sweep_csv(t, q.velocities[k], block[i], !q.scene.head_on());
        continue;
      }
      if (!q.options.keep_events && append_sweep_point_json(t, block[i], q.velocities[k], k == 0)) continue;
      element_prefix(t, k);
      write_collision(js, block[i], q.options.keep_events, &q.velocities[k]);
    } catch (const NonFiniteNumber& e) {
      abandon_non_finite(element_path("points", k, e.what()));
    }
  }
}

// The chunks of a sweep (engine::sweep_chunks) arrive from the workers in any order. A worker
// formats its chunk into a buffer taken from a pool, on its own stack (two std::string objects
// side by side in a vector share a cache line, and every append writes the size field: the lines
// would bounce between the cores), while the chunk's results are still in its cache. A worker
// that hands back a chunk writes every chunk that is next in order, unless another one is
// writing, and gives the buffers back; so the writing overlaps the collisions and the formatting,
// and the pool holds only the chunks in flight (no fresh memory faulted in for every chunk: a
// page fault costs about as much as formatting 4 KB). `also` sees the chunks in order too.
class ChunkWriter {
 public:
  ChunkWriter(std::size_t chunks, Output& out, const engine::BlockSink& also)
      : out_(out), also_(also), text_(chunks), points_(also ? chunks : 0), ready_(chunks) {}

  std::string take(std::size_t reserve) {
    std::string text;
    {
      std::lock_guard<std::mutex> g(lock_);
      if (!pool_.empty()) text = std::move(pool_.back()), pool_.pop_back();
    }
    text.clear();
    text.reserve(reserve);
    return text;
  }

  void finished(std::size_t k, std::string text, std::span<const model::CollisionResult> chunk) {
    std::unique_lock<std::mutex> g(lock_);
    text_[k] = std::move(text);
    if (also_) points_[k].assign(chunk.begin(), chunk.end());
    ready_[k] = 1;
    if (writing_) return;  // the writing thread sees it: it checks ready_ under the lock
    writing_ = true;
    try {
      while (written_ < text_.size() && ready_[written_]) {
        const std::size_t w = written_;
        std::string t = std::move(text_[w]);
        std::vector<model::CollisionResult> points =
            also_ ? std::move(points_[w]) : std::vector<model::CollisionResult>{};
        g.unlock();
        out_.write(t);
        if (also_) also_(w * engine::kChunkPoints, points);
        g.lock();
        pool_.push_back(std::move(t));
        ++written_;
      }
    } catch (...) {
      if (!g.owns_lock()) g.lock();
      writing_ = false;
      throw;
    }
    writing_ = false;
  }

 private:
  Output& out_;
  const engine::BlockSink& also_;
  std::mutex lock_;
  std::vector<std::string> pool_;  // free buffers
  std::vector<std::string> text_;  // per chunk: formatted, not yet written (empty once written)
  std::vector<std::vector<model::CollisionResult>> points_;  // per chunk, for `also`
  std::vector<char> ready_;
  std::size_t written_ = 0;
  bool writing_ = false;
};
}  // namespace

engine::SweepSummary stream_sweep(const SweepRequest& q, const nlohmann::json& head, bool csv, Output& out,
                                  const engine::BlockSink& also) {
  std::string text;
  if (csv && !q.options.angles_deg.empty())
    text = angle_sweep_csv_header();
  else if (csv && q.dem)
    text = q.scene.head_on() ? kDemSweepCsvHeader : kDemSweepObliqueCsvHeader;
  else if (csv)
    text = q.scene.head_on() ? kSweepCsvHeader : kSweepObliqueCsvHeader;
  else
    write_head(text, head), text += ",\n  \"points\": [";
  out.write(text);
  // A point is ~140 bytes of CSV and ~730 of JSON without events: a reserve of about the
  // chunk's text, not a doubling series.
  const std::size_t reserve = engine::kChunkPoints * (csv ? 160 : q.options.keep_events ? 2000 : 800);
  ChunkWriter writer(engine::chunk_count(q.velocities.size()), out, also);
  engine::SweepOptions options = q.options;
  if (q.dem) options.windows = false;
  auto on_chunk = [&](std::size_t k, std::size_t first, std::span<const model::CollisionResult> chunk) {
    std::string t = writer.take(reserve);
    format_points(t, q, csv, first, chunk, 0, chunk.size());
    writer.finished(k, std::move(t), chunk);
  };
  const engine::SweepSummary s = engine::sweep_chunks(q.law, q.scene, q.velocities, q.solver, options, on_chunk);
  if (!csv) {
    text.clear();
    close_array(text, q.velocities.size());
    if (q.dem)
      text += "\n}\n";
    else
      write_tail(text, s);
    out.write(text);
  }
  return s;
}

namespace {
// The code's routine along the path, one point per call (memory: the text of ~1 MB).
void write_dem_points(std::string& text, const Case& c, Output& out) {
  text += ",\n  \"points\": [";
  JsonStream js(text, 2);
  std::size_t i = 0;
  engine::dem_curve(dem_params(c), c.path, c.dem.path_step, [&](const engine::DemPoint& p) {
    element_prefix(text, i);
    try {
      js.begin_object().member("delta_max", p.delta_max).member("force", p.force).member("overlap", p.overlap);
      js.end_object();
    } catch (const NonFiniteNumber& e) {
      abandon_non_finite(element_path("points", i, e.what()));
    }
    ++i;
    if (text.size() > (1u << 20)) out.write(text), text.clear();
  });
  close_array(text, i);
}
}  // namespace

void stream_curve(const engine::Curve& c, const nlohmann::json& head, bool csv, Output& out, const Case* dem) {
  std::string text;
  if (csv) {
    text = csv_header(kCurveColumns);
    const bool dense = !c.points.empty();
    const auto& rows = dense ? c.points : c.vertices;
    char buf[kNumberChars];
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const engine::Vertex& v = rows[i];
      const double cells[] = {v.overlap, v.force, v.f_hys};
      for (std::size_t j = 0; j < 3; ++j) {
        if (!std::isfinite(cells[j]))
          abandon_non_finite(element_path(dense ? "points" : "vertices", i, kCurveColumns[j].name));
        text.append(buf, csv_number(buf, cells[j])), text += ',';
      }
      text += model::branch_name(v.branch);
      text += ',';
      text += dense ? "point" : engine::vertex_kind_name(v.kind);
      text += '\n';
      if (text.size() > (1u << 20)) out.write(text), text.clear();
    }
    out.write(text);
    return;
  }
  write_head(text, head);
  if (dem) write_dem_points(text, *dem, out);
  if (!c.points.empty()) write_vertices(text, "points", c.points, false, out);
  write_vertices(text, "vertices", c.vertices, true, out);
  text += "\n}\n";
  out.write(text);
}

}  // namespace luding::io
