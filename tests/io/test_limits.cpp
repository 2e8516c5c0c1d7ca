// Input limits and message text (issue 12): bounded parse (depth, duplicates, size), printable
// messages cut on UTF-8 boundaries, bounded show(), and the final non-finite check.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/limits.hpp"
#include "io/text.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using nlohmann::json;

TEST_CASE("parse_json refuses depth beyond the limit and accepts it at the limit", "[limits]") {
  const int d = io::limits::kMaxDepth;
  CHECK_NOTHROW(io::parse_json(std::string(d, '[') + std::string(d, ']'), "x"));
  CHECK_THROWS_WITH(io::parse_json(std::string(d + 1, '[') + std::string(d + 1, ']'), "x"),
                    Contains("nesting deeper than 32 levels"));
  // 1e5 levels (the issue's SIGSEGV) end in the same message, at once.
  CHECK_THROWS_WITH(io::parse_json(std::string(100000, '['), "x"), Contains("nesting deeper"));
}

TEST_CASE("duplicate keys name their path; the same key in sibling objects is fine", "[limits]") {
  CHECK_THROWS_WITH(io::parse_json(R"({"a": [{"b": 1}, {"c": 1, "c": 2}]})", "x"), Contains("a[1].c: duplicate key"));
  CHECK_NOTHROW(io::parse_json(R"({"a": [{"c": 1}, {"c": 2}], "c": 3})", "x"));
}

TEST_CASE("parse_json refuses input over the size limit before parsing", "[limits]") {
  const std::string big(io::limits::kMaxInputBytes + 1, ' ');
  CHECK_THROWS_WITH(io::parse_json(big, "big"), Contains("input size limit"));
}

TEST_CASE("check_depth walks a value built in memory without recursion", "[limits]") {
  json deep = json::array();
  for (int i = 0; i < 100000; ++i) deep = json::array({std::move(deep)});
  CHECK_THROWS_AS(io::check_depth(deep, "description"), io::InputError);
  json flat = json::array({1, 2, json::array({3})});
  CHECK_NOTHROW(io::check_depth(flat, "x"));
  // the 1e5-deep value must also be destroyed without recursion (nlohmann's iterative destroy)
}

TEST_CASE("printable escapes control characters and cuts only between UTF-8 characters", "[limits][text]") {
  CHECK(io::printable(std::string("a\0b", 3)) == "a\\u0000b");
  CHECK(io::printable("x\x1b[31m") == "x\\u001b[31m");
  CHECK(io::printable("\xff") == "\\xff");
  const std::string e = "\xc3\xa9";  // é, two bytes
  const std::string cut = io::printable(e + e + e, 5);
  CHECK(cut == e + e + "...");                     // 4 bytes of whole characters, never 5 (half an é)
  CHECK(io::utf8_length("\xed\xa0\x80", 0) == 0);  // a UTF-16 surrogate is not UTF-8
  CHECK(io::utf8_length("\xf0\x9f\x98\x80", 0) == 4);
}

TEST_CASE("show is bounded for huge values and never splits a character", "[limits][text]") {
  json big = json::array();
  for (int i = 0; i < 1000000; ++i) big.push_back(i);
  const std::string s = io::show(big);
  CHECK(s.size() <= 60);
  CHECK(s.substr(s.size() - 3) == "...");
  std::string accents;
  for (int i = 0; i < 40; ++i) accents += "\xc3\xa9";
  const std::string t = io::show(json(accents));
  CHECK(t.size() <= 60);
  CHECK(io::printable(t) == t);  // valid UTF-8 throughout, nothing to escape
}

TEST_CASE("check_finite names the path of a NaN; null stays allowed", "[limits]") {
  json r = {{"energy", {{"left", NAN}}}, {"contact_time", nullptr}};
  CHECK_THROWS_WITH(io::check_finite(r), Contains("energy.left"));
  r["energy"]["left"] = 0.0;
  CHECK_NOTHROW(io::check_finite(r));
}

TEST_CASE("one velocity range", "[limits]") {
  CHECK(io::limits::velocity("v", 1e6) == 1e6);
  CHECK_THROWS_WITH(io::limits::velocity("v", 1.000001e6), Contains("must be in (0, 1e+06]"));
  CHECK_THROWS_AS(io::limits::velocity("v", 0.0), io::InputError);
  CHECK_THROWS_AS(io::limits::velocity("v", NAN), io::InputError);
}

TEST_CASE("collision scales: the window edges in closed form", "[limits]") {
  model::LawParams law;
  law.k1 = 1000.0;
  model::Pair pair{4.0e-6, 5e-4};
  // impact energy m v²/2 = tiny() at v = sqrt(2 tiny / m): just above passes, just below fails.
  const double v_edge = std::sqrt(2.0 * io::limits::tiny() / pair.m_eff);
  CHECK_NOTHROW(io::limits::check_collision(law, pair, 1.01 * v_edge, "v"));
  CHECK_THROWS_WITH(io::limits::check_collision(law, pair, 0.99 * v_edge, "v"), Contains("impact energy"));
}
