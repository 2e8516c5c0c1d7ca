// Several pairs (io/pairs.cpp, dem/exports_multi.cpp): the TARGET's `pairs` checks, the N × N
// matrices in LIGGGHTS' row-major layout, a pair of types without data refused naming it.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/error.hpp"
#include "io/pairs.hpp"

using namespace luding;
using nlohmann::json;

namespace {
json read(const std::string& name) {
  std::ifstream in(std::string(LUDINGCAL_VERIFY_DIR) + "/" + name);
  return json::parse(in);
}

std::string path_of(const json& target) {
  try {
    io::split_pairs(target);
  } catch (const io::InputError& e) {
    return e.path();
  }
  return "";
}

// The numbers after "peratomtypepair N" on the line of `name`.
std::vector<double> row(const std::string& text, const std::string& name) {
  std::istringstream in(text.substr(text.find(name + " peratomtypepair ") + name.size() + 17));
  int n;
  in >> n;
  std::vector<double> v(std::size_t(n * n));
  for (double& x : v) in >> x;
  return v;
}
}  // namespace

TEST_CASE("pairs TARGET: names, types and bodies are checked", "[io][pairs]") {
  const json t = read("fit-pairs.target.json");
  const auto pairs = io::split_pairs(t);
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[1].name == "bead-wall");
  CHECK(pairs[1].i == 1);
  CHECK(pairs[1].j == 2);
  CHECK(pairs[1].target.at("case") == t.at("pairs")[1].at("case"));
  json bad = t;
  bad["pairs"][1]["name"] = "bead-bead";
  CHECK(path_of(bad) == "pairs[1].name");
  bad = t;
  bad["pairs"][1]["types"] = {1, 1};
  CHECK(path_of(bad) == "pairs[1].types");
  bad = t;
  bad["pairs"][1]["types"] = {2, 1};  // type 1 a wall here, a bead in pair 0; and body 1 a bead of type 2
  CHECK(path_of(bad).rfind("pairs[1].case.bodies", 0) == 0);
  bad = t;
  bad["pairs"][0]["types"] = {0, 1};
  CHECK(path_of(bad) == "pairs[0].types[0]");
}

TEST_CASE("pairs TARGET: shared symbols are fittable ones, for all or named pairs, once a pair", "[io][pairs]") {
  json t = read("fit-pairs.target.json");
  const auto pairs = io::split_pairs(t);
  CHECK(io::shared_parameters(t, pairs).empty());
  t["shared"] = json::array({"phi_f", {{"symbol", "kc"}, {"pairs", {"bead-wall"}}}});
  const auto s = io::shared_parameters(t, pairs);
  REQUIRE(s.size() == 2);
  CHECK(s[0].param == fit::Param::phi_f);
  CHECK(s[0].pairs.empty());  // all pairs
  CHECK(s[1].param == fit::Param::kc);
  CHECK(s[1].pairs == std::vector<std::size_t>{1});
  const auto message = [&](const json& shared) -> std::string {
    t["shared"] = shared;
    try {
      io::shared_parameters(t, pairs);
    } catch (const io::InputError& e) {
      return e.path() + ": " + e.message();
    }
    return "";
  };
  CHECK_THAT(message(json::array({"phi_f", "phi"})), Catch::StartsWith("shared[1]: must be a fittable parameter") &&
                                                         Catch::Contains("\"phi\""));
  CHECK_THAT(message(json::array({"kc", {{"symbol", "kc"}, {"pairs", {"bead-wall"}}}})),
             Catch::StartsWith("shared[1]: \"kc\" is shared twice by pair \"bead-wall\""));
  CHECK_THAT(message(json::array({{{"symbol", "kc"}, {"pairs", {"bead-steel"}}}})),
             Catch::StartsWith("shared[0].pairs[0]: \"bead-steel\" is not the name of a pair"));
  CHECK_THAT(message(json::array({{{"symbol", "kc"}}})), Catch::StartsWith("shared[0].pairs: must be a non-empty list"));
  CHECK_THAT(message("phi_f"), Catch::StartsWith("shared: must be a non-empty list"));
  CHECK_THAT(message(json::array()), Catch::StartsWith("shared: must be a non-empty list"));
}

TEST_CASE("pairs export: symmetric N x N matrices, each pair own values, a missing pair named", "[io][pairs]") {
  const json r = read("fit-pairs.json");
  const std::string text = io::export_pairs(r, "liggghts-luding", std::nullopt);
  const double k11 = r.at("pairs")[0].at("parameters").at("k1"), k12 = r.at("pairs")[1].at("parameters").at("k1");
  REQUIRE(k11 != k12);
  const std::vector<double> k = row(text, "LoadingStiffness");
  REQUIRE(k.size() == 4);
  CHECK(k[0] == k11);  // (1, 1)
  CHECK(k[1] == k12);  // (1, 2)
  CHECK(k[2] == k12);  // (2, 1)
  CHECK(row(text, "coefficientRestitution")[0] == 0.85);
  CHECK(text.find("primitive type 2 zplane 0.0 limitForce on") != std::string::npos);
  json missing = r;
  missing["pairs"].erase(0);  // only bead-wall: the beads never meet each other in the data
  try {
    io::export_pairs(missing, "liggghts-luding", std::nullopt);
    FAIL("exported without the bead-bead pair");
  } catch (const io::InputError& e) {
    CHECK(std::string(e.what()).find("types [1, 1]") != std::string::npos);
  }
  // Fitted at LIGGGHTS' 1 us: at that step no shift is stated; at 2 us each pair's replayed shift in e.
  std::vector<std::string> shift;
  CHECK(io::export_pairs(r, "liggghts-luding", 1e-6, &shift).find("shift in e") == std::string::npos);
  CHECK(shift.empty());
  const std::string at2 = io::export_pairs(r, "liggghts-luding", 2e-6, &shift);
  REQUIRE(shift.size() == 8);  // per pair: the heading and its 3 velocities
  CHECK(shift[0].rfind("bead-bead: shift in e at dt = 2e-06 s", 0) == 0);
  CHECK(shift[4].rfind("bead-wall: shift in e", 0) == 0);
  CHECK(at2.find("# " + shift[7] + "\n") != std::string::npos);
  // Yade: one material per type; the wall's solved from the bead-wall pair through 2ab/(a + b).
  const std::string yade = io::export_pairs(r, "yade", std::nullopt);
  CHECK(yade.find("utils.wall(0.0, axis=2, sense=0, material=mats[2])") != std::string::npos);
  try {
    io::export_pairs(missing, "yade", std::nullopt);
    FAIL("exported to yade without the bead-bead pair");
  } catch (const io::InputError& e) {
    CHECK(std::string(e.what()).find("types [1, 1]") != std::string::npos);
  }
}
