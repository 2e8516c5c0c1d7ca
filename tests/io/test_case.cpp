// CASE.json → model types: symbols vs ratios, k1 from eq. (1), damping from eq. (10), geometry
// of §1, and the malformed corpus naming its keys.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "io/case.hpp"
#include "io/error.hpp"
#include "model/damping.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using nlohmann::json;

namespace {
json base() {
  return json::parse(R"({"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 2e-3, "density": 2000}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.05,
                "coefficientRestitution": 0.7, "contact_distance_factor": 1.0},
    "impact": {"velocity": 0.5}})");
}
}  // namespace

TEST_CASE("ratios and geometry resolve as in docs/model.md section 1-2", "[case]") {
  const io::Case c = io::parse_case(base(), io::Needs{.mass = true, .impact = true});
  CHECK(c.law.k1 == 1000);
  CHECK(c.law.kp == 5000);
  CHECK(c.law.kc == 500);
  CHECK_THAT(c.pair.r_eff, WithinRel(2e-3 / 3, 1e-15));  // R* = R_i R_j/(R_i + R_j)
  CHECK_THAT(c.law.a12, WithinRel(4e-3 / 3, 1e-15));     // a12 = 2R*
  const double mi = 2000 * 4.0 / 3 * M_PI * 1e-9, mj = 8 * mi;
  CHECK_THAT(c.pair.m_eff, WithinRel(mi * mj / (mi + mj), 1e-14));
  CHECK_THAT(c.law.gamma_n, WithinRel(model::gamma_from_restitution(0.7, c.pair.m_eff, 1000), 1e-15));
  CHECK(c.law.delta_c == 0.0);  // cdf = 1 switches the non-contact force off
  CHECK(c.scene.approach_speed == 0.5);
}

TEST_CASE("absolute symbols and defaults", "[case]") {
  json j = base();
  j["contact"] = {{"k1", 1000}, {"kp", 3000}, {"phi_f", 0.1}};
  const io::Case c = io::parse_case(j, io::Needs{});
  CHECK(c.law.kp == 3000);
  CHECK(c.law.kc == 0.0);       // default kc = 0
  CHECK(c.law.f0 == 0.0);       // manual default pullOffForce = 0
  CHECK(c.law.gamma_n == 0.0);  // default e = 1
  // Default contact_distance_factor 1.01 (manual): δc = 0.01 (R_i + R_j).
  CHECK_THAT(c.law.delta_c, WithinRel(0.01 * 3e-3, 1e-12));
}

TEST_CASE("k1 from the characteristic velocity, eq. (1), with useCharacteristicVelocity", "[case]") {
  json j = json::parse(R"({"bodies": [{"radius": 1.5e-3, "density": 2500, "youngsModulus": 5e6, "poissonsRatio": 0.45},
                                      {"radius": 1.5e-3, "density": 2500, "youngsModulus": 5e6, "poissonsRatio": 0.45}],
    "contact": {"characteristicVelocity": 2.0, "coefficientMaxElasticStiffness": 5, "coefficientPlasticityDepth": 0.05}})");
  CHECK_THAT(io::parse_case(j, io::Needs{}).law.k1, WithinRel(1378.10, 1e-5));  // issue example
  j["contact"]["elasticStiffness"] = 1000;
  CHECK(io::parse_case(j, io::Needs{}).law.k1 == 1000);  // off (default): elasticStiffness wins
  j["contact"]["useCharacteristicVelocity"] = "on";
  CHECK_THAT(io::parse_case(j, io::Needs{}).law.k1, WithinRel(1378.10, 1e-5));
}

TEST_CASE("sphere-wall: R* = R_i, m* = m_i, rigid wall", "[case]") {
  json j = base();
  j["bodies"][1] = {{"wall", true}};
  const io::Case c = io::parse_case(j, io::Needs{.mass = true});
  CHECK(c.pair.r_eff == 1e-3);
  CHECK_THAT(c.pair.m_eff, WithinRel(2000 * 4.0 / 3 * M_PI * 1e-9, 1e-14));
  // Solid sphere on a wall: m_t = m/(1 + m R²/(2/5 m R²)) = 2/7 m.
  CHECK_THAT(c.scene.tangential.m_t, WithinRel(2.0 / 7.0 * c.pair.m_eff, 1e-14));
}

TEST_CASE("sweep ranges include both ends", "[case]") {
  const auto v = io::parse_velocity_list(json::parse(R"({"from": 0.01, "to": 10, "count": 4})"), "sweep.velocities");
  REQUIRE(v.size() == 4);
  CHECK_THAT(v[1], WithinRel(0.1, 1e-14));
  CHECK(v[3] == 10);
  const auto l = io::parse_velocity_list(json::parse(R"({"from": 1, "to": 2, "count": 3, "spacing": "linear"})"), "s");
  CHECK(l[1] == 1.5);
}

TEST_CASE("a long sweep range is the same list on any number of threads", "[case]") {
  // 5e4 points: generated in parallel (above the io threshold); each is a · (b/a)^(i/(n−1)).
  const json range = json::parse(R"({"from": 0.001, "to": 10, "count": 50000})");
  const auto one = io::parse_velocity_list(range, "v", 1), two = io::parse_velocity_list(range, "v", 2);
  REQUIRE(one.size() == 50000);
  CHECK(one == two);
  CHECK(one == io::parse_velocity_list(range, "v", 3));
  bool formula = true;
  for (std::size_t i = 0; i + 1 < one.size(); ++i)
    formula = formula && one[i] == 0.001 * std::pow(10 / 0.001, double(i) / 49999.0);
  CHECK(formula);
  CHECK(one.back() == 10);
}

TEST_CASE("malformed corpus: every file names its key", "[case][malformed]") {
  std::ifstream manifest(std::string(LUDINGCAL_MALFORMED_DIR) + "/expected.tsv");
  std::string line;
  int n = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const auto tab2 = line.find('\t', tab + 1);  // optional third column: the command
    const std::string file = line.substr(0, tab), want = line.substr(tab + 1, tab2 - tab - 1);
    const std::string command = tab2 == std::string::npos ? "curve" : line.substr(tab2 + 1);
    const io::Needs needs = command == "collide" ? io::Needs{.mass = true, .impact = true}
                            : command == "sweep" ? io::Needs{.mass = true, .sweep = true}
                                                 : io::Needs{.path = true};
    INFO(file);
    CHECK_THROWS_WITH(io::load_case(std::string(LUDINGCAL_MALFORMED_DIR) + "/" + file, needs), Contains(want));
    ++n;
  }
  CHECK(n >= 30);
}
