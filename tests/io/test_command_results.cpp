// The command results io/ builds for the CLI and the Python module (io/command_results.hpp,
// io/dem.hpp, io/export.hpp): each agrees with an independent engine call or with its other form.
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "dem/exports.hpp"
#include "engine/collide.hpp"
#include "io/command_results.hpp"
#include "io/dem.hpp"
#include "io/export.hpp"
#include "model/time_step.hpp"
#include "io/error.hpp"
#include "io/export.hpp"

using namespace luding;
using nlohmann::json;

namespace {
json base() {
  return json::parse(R"({"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.05,
                "coefficientRestitution": 0.8},
    "sweep": {"velocities": [0.05, 0.3, 1.0, 2.5]}})");
}
}  // namespace

TEST_CASE("sweep_result: every point is the engine's collision at its velocity", "[io][results]") {
  const io::Case c = io::parse_case(base(), io::Needs{.mass = true, .sweep = true});
  const json j = io::sweep_result(c, engine::SweepOptions{});
  REQUIRE(j.at("points").size() == c.sweep_velocities.size());
  CHECK(j.at("ludingcal").at("command") == "sweep");
  for (std::size_t i = 0; i < c.sweep_velocities.size(); ++i) {
    model::Scene s = c.scene;
    s.approach_speed = c.sweep_velocities[i];
    const model::CollisionResult r = engine::collide(c.law, s, c.solver);
    CHECK(j.at("points")[i].at("restitution").get<double>() == r.restitution);
    CHECK(j.at("points")[i].at("max_overlap").get<double>() == r.max_overlap);
  }
}

TEST_CASE("dem_sweep_text: the CSV rows are the JSON points", "[io][results][dem]") {
  json in = base();
  in["dem"] = {{"code", "yade"}, {"steps_per_period", 30}};
  const io::Case c = io::parse_case(in, io::Needs{.mass = true, .sweep = true});
  const json j = json::parse(io::dem_sweep_text(c, false, false));
  std::istringstream csv(io::dem_sweep_text(c, true, false));
  std::string line;
  std::getline(csv, line);
  CHECK(line.rfind("velocity,restitution,stuck,", 0) == 0);
  std::size_t i = 0;
  for (; std::getline(csv, line); ++i) {
    REQUIRE(i < j.at("points").size());
    std::istringstream row(line);
    std::string v, e;
    std::getline(row, v, ',');
    std::getline(row, e, ',');
    // The shortest text of the same double (io::csv_number), as the streamed sweep CSV.
    const double jv = j.at("points")[i].at("velocity").get<double>();
    const double je = j.at("points")[i].at("restitution").get<double>();
    CHECK(std::strtod(v.c_str(), nullptr) == jv);
    CHECK(std::strtod(e.c_str(), nullptr) == je);
    char b[64];
    CHECK(v == std::string(b, std::to_chars(b, b + sizeof b, jv).ptr));
    CHECK(e == std::string(b, std::to_chars(b, b + sizeof b, je).ptr));
  }
  CHECK(i == c.sweep_velocities.size());
  CHECK_THROWS_WITH(io::dem_sweep_text(c, false, true), Catch::Matchers::Contains("--plot is not available"));
}

TEST_CASE("fitted_export is the export of the case with the fitted law", "[io][results][export]") {
  const io::Case c = io::parse_case(base(), io::Needs{.mass = true});
  model::LawParams fitted = c.law;
  fitted.k1 *= 2.0;
  fitted.kp *= 2.0;
  io::Case f = c;
  f.law = fitted;
  const json j = io::fitted_export(c, fitted, "yade");
  CHECK(j.at("code") == "yade");
  // The export of a fit result of the continuum law (no dem), at t_c/50 on the fitted kp.
  const io::ExportSource s{f, true, {}, {}};
  CHECK(j.at("text").get<std::string>() ==
        io::export_at(s, "yade", model::fixed_step(0.0, 50.0, c.pair.m_eff, fitted.kp)));
  CHECK(j.at("text").get<std::string>().find("the fit assumed the continuum law") != std::string::npos);
  CHECK(j.at("text").get<std::string>() != io::export_case(c, "yade"));  // the fitted k1 is written
}
