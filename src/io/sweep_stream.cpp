// stream_sweep and stream_curve (result_stream.hpp): the layout of nlohmann's dump(2) of the
// result document, written member by member.
#include <algorithm>

#include "number_format.hpp"
#include "result_stream.hpp"

namespace luding::io {

namespace {
// The head members (all sort before "points"), leaving the top object open.
void write_head(std::string& text, const nlohmann::json& head) {
  JsonStream js(text);
  js.begin_object();
  for (const auto& [k, v] : head.items()) js.key(k).value(v);
}

// Each element of an array member of the top object sits at level 2 (four spaces).
void element_prefix(std::string& text, std::size_t index) { text += index ? ",\n    " : "\n    "; }
void close_array(std::string& text, std::size_t count) { text += count ? "\n  ]" : "]"; }

void write_tail(std::string& text, const engine::SweepSummary& s) {
  text += ",\n  \"sticking_windows\": ";
  JsonStream w(text, 1);
  w.begin_array();
  for (const auto& [a, b] : s.sticking_windows) w.begin_array().number(a).number(b).end_array();
  w.end_array();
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
  for (std::size_t i = 0; i < rows.size(); ++i) {
    element_prefix(text, i);
    JsonStream js(text, 2);
    write_vertex(js, rows[i], with_kind);
    if (text.size() > (1u << 20)) out.write(text), text.clear();
  }
  close_array(text, rows.size());
}
}  // namespace

engine::SweepSummary stream_sweep(const SweepRequest& q, const nlohmann::json& head, bool csv, Output& out,
                                  const engine::BlockSink& also) {
  std::string text;
  if (csv) text = q.scene.head_on() ? kSweepCsvHeader : kSweepObliqueCsvHeader;
  else write_head(text, head), text += ",\n  \"points\": [";
  out.write(text);
  // Formatting is split over the threads too: slices of each block, written in order afterwards.
  const unsigned threads = engine::worker_count(q.options.threads, q.velocities.size());
  std::vector<std::string> slices(threads == 1 ? 1 : 4 * threads);
  auto on_block = [&](std::size_t first, std::span<const model::CollisionResult> block) {
    const std::size_t per = (block.size() + slices.size() - 1) / slices.size();
    engine::parallel_for(slices.size(), threads, [&](std::size_t s) {
      std::string& t = slices[s];
      t.clear();
      for (std::size_t i = s * per; i < std::min(block.size(), (s + 1) * per); ++i) {
        const std::size_t k = first + i;
        if (csv) {
          append_sweep_csv(t, q.velocities[k], block[i], !q.scene.head_on());
          continue;
        }
        element_prefix(t, k);
        JsonStream js(t, 2);
        write_collision(js, block[i], q.options.keep_events, &q.velocities[k]);
      }
    });
    for (const auto& t : slices) out.write(t);
    if (also) also(first, block);
  };
  const engine::SweepSummary s = engine::sweep_blocks(q.law, q.scene, q.velocities, q.solver, q.options, on_block);
  if (!csv) {
    text.clear();
    close_array(text, q.velocities.size());
    write_tail(text, s);
    out.write(text);
  }
  return s;
}

void stream_curve(const engine::Curve& c, const nlohmann::json& head, bool csv, Output& out) {
  std::string text;
  if (csv) {
    text = csv_header(kCurveColumns);
    const bool dense = !c.points.empty();
    char buf[kNumberChars];
    for (const auto& v : dense ? c.points : c.vertices) {
      for (double x : {v.overlap, v.force, v.f_hys}) text.append(buf, csv_number(buf, x)), text += ',';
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
  if (!c.points.empty()) write_vertices(text, "points", c.points, false, out);
  write_vertices(text, "vertices", c.vertices, true, out);
  text += "\n}\n";
  out.write(text);
}

}  // namespace luding::io
