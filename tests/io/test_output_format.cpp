// Streamed results (io/result_stream.hpp) against the nlohmann mapping they replace
// (io/results.hpp): same document, same layout; numbers in shortest round-trip form.
#include <algorithm>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "engine/collide.hpp"
#include "io/json_stream.hpp"
#include "io/number_format.hpp"
#include "io/result_fields.hpp"
#include "io/result_stream.hpp"
#include "io/results.hpp"
#include "section5.hpp"

using namespace luding;
using nlohmann::json;

namespace {
std::string json_text(double x) {
  char b[io::kNumberChars];
  return {b, io::json_number(b, x)};
}
std::string csv_text(double x) {
  char b[io::kNumberChars];
  return {b, io::csv_number(b, x)};
}

// A result whose numbers nlohmann prints in their shortest form (so the texts must be equal byte
// for byte) and which has every optional block: capture, events, spin.
model::CollisionResult every_block(bool orbit) {
  model::CollisionResult r;
  r.restitution = 0.0, r.stuck = true, r.contact_time = NAN, r.max_overlap = 6.25e-05, r.max_force = 1000.0;
  r.residual_overlap = -0.0, r.exit_velocity = 1e-300, r.restitution_tangential = 0.5;
  r.spin_out_i = -12.5, r.spin_out_j = 3.0, r.orbit = orbit, r.orbit_low = 1e-5, r.orbit_high = 2e-4;
  r.rest_overlap = 1e15;
  r.events = {{0.0, model::EventKind::contact_start, model::Branch::loading, 0.0, 0.0},
              {1.5e-6, model::EventKind::peak, model::Branch::unloading, 1e-4, 0.1}};
  r.energy = {1e-6, 2.5e-7, 1e-7, 0.0, 0.0, 6.5e-7};
  r.solver = {"exact", 0, 0, 2};
  return r;
}
}  // namespace

TEST_CASE("json_number lays out as nlohmann does at its fixed/exponent boundaries", "[output]") {
  // nlohmann: fixed point for 1e-5 <= |x| < 1e15 with ".0" on integers, else d.ddde±XX.
  for (double x :
       {0.0,    -0.0,    1.0,   -2.5,     1000.0, 1e14,   123456789012345.0,      1e15,    1e16, 1e-4,     1e-5,
        1.5e-5, 9.99e-6, 0.001, 6.25e-05, 100.5,  5e-324, 1.7976931348623157e308, -1e-300, 0.1,  1.0 / 3.0})
    CHECK(json_text(x) == json(x).dump());
  CHECK(json_text(NAN) == "null");
  CHECK(json_text(INFINITY) == "null");
}

TEST_CASE("json_number and csv_number round-trip every double and are never longer than nlohmann's", "[output]") {
  std::mt19937_64 bits(20261217);  // seed: the date of this test
  long shorter = 0;
  for (int i = 0; i < 200000; ++i) {
    std::uint64_t u = bits();
    double x;
    std::memcpy(&x, &u, sizeof x);
    if (!std::isfinite(x)) continue;
    const std::string ours = json_text(x), theirs = json(x).dump();
    REQUIRE(std::strtod(ours.c_str(), nullptr) == x);
    REQUIRE(std::strtod(csv_text(x).c_str(), nullptr) == x);
    REQUIRE(ours.size() <= theirs.size());  // Grisu2 is not always shortest; to_chars is
    shorter += ours.size() < theirs.size();
  }
  CHECK(shorter < 200000 / 20);  // the layouts agree; only Grisu2's rare longer digit strings differ
}

TEST_CASE("csv_number is std::to_chars' shortest text, byte for byte", "[output]") {
  // Random bit patterns, then the %f / %e boundaries: integers, decimals and powers of ten.
  const auto same = [](double x) {
    char ours[io::kNumberChars], theirs[io::kNumberChars];
    const std::string a(ours, io::csv_number(ours, x));
    const std::string b(theirs, std::to_chars(theirs, theirs + sizeof theirs, x).ptr);
    if (a != b) UNSCOPED_INFO(a << " != " << b);
    return a == b;
  };
  std::mt19937_64 bits(20261218);
  for (int i = 0; i < 1000000; ++i) {
    std::uint64_t u = bits();
    double x;
    std::memcpy(&x, &u, sizeof x);
    REQUIRE(same(x));
  }
  for (int e = -330; e <= 310; ++e)
    for (double m : {1.0, 1.5, 9.99, 12.0, 123456.0, 100.0, 99999.0, 1.0 / 3.0})
      for (double s : {1.0, -1.0}) REQUIRE(same(s * m * std::pow(10.0, e)));
  for (double x : {0.0, -0.0, 5e-324, 1.7976931348623157e308, 1e5, 99999.0, 1e-5, 1e-4, 0.001, 123456.7,
                   -4282315269676735488.0, 0x1p53, 0x1p53 + 2.0, 0x1p60, double(NAN), double(INFINITY)})
    CHECK(same(x));
}

TEST_CASE("a streamed collision is collision_json's dump(2), byte for byte", "[output]") {
  for (bool orbit : {false, true}) {
    for (bool events : {false, true}) {
      const model::CollisionResult r = every_block(orbit);
      json dom = io::collision_json(r, events);
      dom["velocity"] = 0.25;
      std::string text;
      io::JsonStream js(text);
      const double v = 0.25;
      io::write_collision(js, r, events, &v);
      CHECK(text == dom.dump(2));
    }
  }
}

TEST_CASE("streamed collisions of every engine parse to collision_json", "[output]") {
  const model::LawParams p = testing::sticking_law();  // cases/sweep-sticking.json: captures at low v
  model::Scene s;
  s.pair = testing::sticking_pair();
  for (const char* method : {"exact", "rk8pd", "verlet"}) {
    for (double v : {1e-3, 0.1, 3.0}) {
      s.approach_speed = v;
      engine::SolverConfig c;
      c.method = *engine::method_by_name(method);
      const model::CollisionResult r = engine::collide(p, s, c);
      json dom = io::collision_json(r, true);
      dom["velocity"] = v;
      std::string text;
      io::JsonStream js(text, 2);
      io::write_collision(js, r, true, &v);
      CHECK(json::parse(text) == dom);
    }
  }
}

TEST_CASE("JsonStream nests, re-indents dumped blocks and writes empty containers as nlohmann", "[output]") {
  const json block = {{"a", {1, 2, {{"b", "x\ny\"\x01"}}}}, {"empty", json::object()}, {"none", json::array()}};
  std::string text;
  io::JsonStream js(text);
  js.begin_object().key("block").value(block).key("list").begin_array().begin_array().end_array();
  js.begin_object().end_object().integer(-7).boolean(false).null().end_array().end_object();
  const json dom = {{"block", block}, {"list", {json::array(), json::object(), -7, false, nullptr}}};
  CHECK(text == dom.dump(2));
}

TEST_CASE("JsonStream keys with a NUL, a quote or a control byte are escaped whole, never cut", "[output]") {
  // Issue 21: result keys holding NUL were truncated and could merge with another key.
  const std::string nul("a\0b", 3);
  std::string text;
  io::JsonStream js(text);
  js.begin_object().key(nul).integer(1).key("a").integer(2).key("q\"x\n").integer(3).end_object();
  const json back = json::parse(text);
  CHECK(back.size() == 3);
  CHECK(back.at(nul) == 1);
  CHECK(back.at("a") == 2);
  CHECK(back.at("q\"x\n") == 3);
  CHECK(text.find(std::string(1, '\0')) == std::string::npos);  // \u0000, never a raw NUL byte
}

namespace {
// What format_points wrote before the fixed-piece writer: the separator, then write_collision at
// level 2 (the point is an element of the top object's "points").
std::string general_point(const model::CollisionResult& r, double v, bool first) {
  std::string text = first ? "\n    " : ",\n    ";
  io::JsonStream js(text, 2);
  io::write_collision(js, r, false, &v);
  return text;
}
}  // namespace

TEST_CASE("a sweep point from fixed pieces is write_collision's text, byte for byte", "[output]") {
  std::vector<model::CollisionResult> shapes{every_block(false), every_block(true)};
  const model::LawParams p = testing::sticking_law();  // cases/sweep-sticking.json: captures at low v
  model::Scene s;
  s.pair = testing::sticking_pair();
  for (const char* method : {"exact", "rk8pd", "verlet"})  // verlet: the energy note
    for (double v : {1e-3, 0.1, 3.0}) {                    // 1e-3 sticks (a capture)
      s.approach_speed = v;
      engine::SolverConfig c;
      c.method = *engine::method_by_name(method);
      shapes.push_back(engine::collide(p, s, c));
    }
  shapes.push_back(shapes.back());
  shapes.back().contact_time = NAN, shapes.back().stuck = true, shapes.back().rest_overlap = 2e-7;  // null contact_time
  shapes.back().restitution_tangential = 0.25, shapes.back().spin_out_i = 1.0, shapes.back().spin_out_j = -2.0;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (bool first : {true, false}) {
      const model::CollisionResult& r = shapes[i];
      INFO("shape " << i << ": " << general_point(r, 0.125, first));
      std::string fast;
      REQUIRE(io::append_sweep_point_json(fast, r, 0.125, first));
      CHECK(fast == general_point(r, 0.125, first));
    }
}

TEST_CASE("the fixed-piece sweep point leaves a non-finite number or an odd name to write_collision", "[output]") {
  const auto declines = [](const model::CollisionResult& r) {
    std::string text = "kept";
    const bool wrote = io::append_sweep_point_json(text, r, 0.5, false);
    return !wrote && text == "kept";
  };
  model::CollisionResult r = every_block(false);
  r.energy.viscous = NAN;
  CHECK(declines(r));
  r = every_block(true);
  r.orbit_low = INFINITY;
  CHECK(declines(r));
  r = every_block(false);
  r.stuck = false;  // a rebound needs its contact time
  CHECK(declines(r));
  r = every_block(false);
  r.spin_out_j = NAN;
  CHECK(declines(r));
  r = every_block(false);
  r.solver.method = "odd\"name";
  CHECK(declines(r));
  std::string text;
  CHECK_FALSE(io::append_sweep_point_json(text, every_block(false), NAN, true));  // the velocity
}

TEST_CASE("the fixed-piece sweep point tests each table row as its null rule says", "[output]") {
  // Row by row (io/result_fields.hpp): a `never` row that is not finite sends the point to
  // write_collision (which names it); a `when_undefined` row is written null, as there.
  using R = model::CollisionResult;
  for (const io::ResultField& f : io::kResultFields) {
    if (f.group != io::FieldGroup::none || f.when != io::FieldWhen::always) continue;
    INFO(f.key);
    model::CollisionResult r = every_block(false);
    r.stuck = false, r.contact_time = 1e-6, r.residual_overlap = 2e-9;  // every value distinct
    for (double R::*m : {&R::contact_time, &R::exit_velocity, &R::max_force, &R::max_overlap, &R::residual_overlap,
                         &R::restitution, &R::restitution_tangential})
      if (f.get(r) == r.*m) r.*m = NAN;  // the member this row reads (their test values differ)
    REQUIRE(std::isnan(f.get(r)));
    std::string fast;
    const bool wrote = io::append_sweep_point_json(fast, r, 0.5, true);
    CHECK(wrote == (f.null == io::FieldNull::when_undefined));
    if (wrote) {
      CHECK(fast == general_point(r, 0.5, true));
      CHECK(fast.find("\"" + std::string(f.key) + "\": null") != std::string::npos);
    } else {
      CHECK(fast.empty());
    }
  }
}
