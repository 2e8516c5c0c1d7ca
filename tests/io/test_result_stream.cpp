// The streamed writers (io/result_stream.hpp) never print a NaN or an infinity where a result
// needs a number (docs/cli.md "A result never holds a NaN"): the field is named, the output
// abandoned and an -o temporary removed. Only the documented nullable fields are null / empty.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "io/json_stream.hpp"
#include "io/output.hpp"
#include "io/result_stream.hpp"
#include "section5.hpp"

using namespace luding;
namespace fs = std::filesystem;

namespace {
model::CollisionResult rebound() {  // finite everywhere, head-on (restitution_tangential NaN)
  model::CollisionResult r;
  r.restitution = 0.5, r.stuck = false, r.contact_time = 1e-4, r.max_overlap = 1e-6, r.max_force = 2.0;
  r.residual_overlap = 5e-7, r.exit_velocity = 0.05, r.restitution_tangential = NAN;
  r.events = {{0.0, model::EventKind::contact_start, model::Branch::loading, 0.0, 0.0},
              {1e-5, model::EventKind::peak, model::Branch::unloading, 1e-6, 2.0}};
  r.energy = {1e-6, 2.5e-7, 1e-7, 0.0, 0.0, 6.5e-7};
  r.solver = {"exact", 0, 0, 2};
  return r;
}

// The path NonFiniteNumber names when r is streamed (events included), "" when it streams.
std::string json_failure(const model::CollisionResult& r) {
  std::string text;
  io::JsonStream js(text, 2);
  const double v = 0.1;
  try {
    io::write_collision(js, r, true, &v);
  } catch (const io::NonFiniteNumber& e) {
    return e.what();
  }
  return "";
}

std::string csv_failure(const model::CollisionResult& r, std::string* row = nullptr) {
  std::string text;
  try {
    io::append_sweep_csv(text, 0.1, r);
  } catch (const io::NonFiniteNumber& e) {
    return e.what();
  }
  if (row) *row = text;
  return "";
}

struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string p = (fs::temp_directory_path() / "ludingcal-test-stream-XXXXXX").string();
    REQUIRE(::mkdtemp(p.data()));
    path = p;
  }
  ~ScratchDir() { fs::remove_all(path); }
  bool empty() const { return fs::directory_iterator(path) == fs::directory_iterator(); }
};
}  // namespace

TEST_CASE("a non-finite number in a streamed collision is named by its path", "[output]") {
  CHECK(json_failure(rebound()).empty());  // restitution_tangential of a head-on impact: null
  model::CollisionResult r = rebound();
  r.max_force = NAN;
  CHECK(json_failure(r) == "max_force");
  r = rebound(), r.energy.viscous = INFINITY;
  CHECK(json_failure(r) == "energy.viscous");
  r = rebound(), r.events[1].t = NAN;
  CHECK(json_failure(r) == "events[1].t");
  r = rebound(), r.contact_time = NAN;  // undefined only for a capture
  CHECK(json_failure(r) == "contact_time");
  r.stuck = true, r.rest_overlap = 1e-7;
  CHECK(json_failure(r).empty());
  r.rest_overlap = -INFINITY;
  CHECK(json_failure(r) == "capture.rest_overlap");
}

TEST_CASE("a non-finite number in a streamed CSV row is named by its column", "[output]") {
  model::CollisionResult r = rebound();
  r.exit_velocity = -INFINITY;
  CHECK(csv_failure(r) == "exit_velocity");
  r = rebound(), r.restitution = NAN;
  CHECK(csv_failure(r) == "restitution");
  r = rebound(), r.contact_time = NAN;
  CHECK(csv_failure(r) == "contact_time");
  r.stuck = true, r.restitution = 0.0;  // a capture: contact_time is an empty cell
  std::string row;
  CHECK(csv_failure(r, &row).empty());
  CHECK(row == "0.1,0,1,,1e-06,2,5e-07,0.05\n");
}

TEST_CASE("a non-finite curve vertex abandons the -o file: no target, no temporary", "[output]") {
  ScratchDir d;
  engine::Curve c;
  c.vertices = {{0.0, 0.0, 0.0, 0.0, model::Branch::loading, engine::VertexKind::start},
                {1e-6, NAN, 1.0, 1e-6, model::Branch::unloading, engine::VertexKind::turning_point}};
  for (bool csv : {false, true}) {
    const std::string target = (d.path / "curve.out").string();
    try {
      io::Output out(target);
      io::stream_curve(c, nlohmann::json{{"command", "curve"}}, csv, out);
      out.commit();
      FAIL("streamed a NaN force");
    } catch (const std::logic_error& e) {
      CHECK_THAT(e.what(), Catch::Contains("non-finite number at vertices[1].force"));
    }
    CHECK(d.empty());
  }
}

TEST_CASE("a non-finite number in a sweep's head abandons the -o file; m_eff may be null", "[output]") {
  ScratchDir d;
  const model::LawParams p = testing::sticking_law();  // cases/sweep-sticking.json: captures at low v
  model::Scene s;
  s.pair = testing::sticking_pair();
  const std::vector<double> v = {0.1, 1.0};
  const engine::SolverConfig solver;
  const std::string target = (d.path / "sweep.json").string();
  {
    io::Output out(target);
    const nlohmann::json head = {{"configuration", {{"pair", {{"m_eff", NAN}}}}}};
    io::stream_sweep({p, s, v, solver, {}}, head, false, out);
    out.commit();
  }
  CHECK(fs::exists(target));
  fs::remove(target);
  try {
    io::Output out(target);
    io::stream_sweep({p, s, v, solver, {}}, {{"derived", {{"x", {1.0, INFINITY}}}}}, false, out);
    out.commit();
    FAIL("streamed an infinite head");
  } catch (const std::logic_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("non-finite number at derived.x[1]"));
  }
  CHECK(d.empty());
}

TEST_CASE("a sweep of many chunks streams the same CSV on 1 and 3 threads", "[output]") {
  const model::LawParams p = testing::sticking_law();  // cases/sweep-sticking.json: captures at low v
  model::Scene s;
  s.pair = testing::sticking_pair();
  const std::vector<double> v =
      testing::log_range(1e-3, 10, 3 * engine::kChunksAhead * engine::kChunkPoints + 17);  // chunks in any order
  std::string text[2];
  for (int t : {0, 1}) {
    engine::SweepOptions o;
    o.threads = t ? 3 : 1;
    io::Output out = io::Output::in_memory(text[t]);
    io::stream_sweep({p, s, v, engine::SolverConfig{}, o}, {}, true, out);
    out.commit();
  }
  const engine::SweepResult r = engine::sweep(p, s, v, engine::SolverConfig{});
  std::string expected = io::kSweepCsvHeader;
  for (std::size_t i = 0; i < v.size(); ++i) io::append_sweep_csv(expected, v[i], r.points[i]);
  CHECK(text[0] == expected);
  CHECK(text[1] == expected);
}

TEST_CASE("a streamed sweep shows `also` every point once, in order, on 3 threads", "[output]") {
  const model::LawParams p = testing::sticking_law();  // cases/sweep-sticking.json: captures at low v
  model::Scene s;
  s.pair = testing::sticking_pair();
  const std::vector<double> v = testing::log_range(1e-3, 10, 2 * engine::kChunksAhead * engine::kChunkPoints + 5);
  const engine::SweepResult whole = engine::sweep(p, s, v, engine::SolverConfig{});
  engine::SweepOptions o;
  o.threads = 3;
  std::string text;
  io::Output out = io::Output::in_memory(text);
  std::size_t next = 0;
  bool same = true;
  io::stream_sweep({p, s, v, engine::SolverConfig{}, o}, {}, true, out, [&](std::size_t first, auto block) {
    same = same && first == next;  // one call at a time: the writer calls it in order
    for (std::size_t i = 0; i < block.size(); ++i)
      same = same && block[i].restitution == whole.points[first + i].restitution;
    next = first + block.size();
  });
  CHECK(same);
  CHECK(next == v.size());
}
