// The command results io/ builds for the CLI and the Python module (app/results.hpp,
// io/dem.hpp, io/export.hpp): each agrees with an independent engine call or with its other form.
#include <catch2/catch.hpp>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "dem/exports.hpp"
#include "engine/collide.hpp"
#include "app/results.hpp"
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
  const json j = app::sweep_result(c, engine::SweepOptions{});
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

TEST_CASE("a case with dem reaches the replay through every door", "[io][results][dem]") {
  // issue 19: `check` and the Python module called engine::collide with the case's solver and
  // got the continuum (e = 0.725666 for cases/collide-dem-liggghts.json instead of 0.725175).
  json in = base();
  in["impact"] = {{"velocity", 2.5}};
  in["dem"] = {{"code", "liggghts-luding"}, {"steps_per_period", 20}, {"phase", "average"}, {"phases", 4}};
  const io::Case c = io::parse_case(in, io::Needs{.mass = true, .impact = true, .sweep = true});
  REQUIRE(c.solver.dem.on);
  const model::CollisionResult door = engine::collide(c.law, c.scene, c.solver);
  CHECK(std::string(door.solver.method) == "dem:liggghts-luding");
  const json collide = app::collide_result(c);  // what `collide` and `check` pin
  CHECK(collide.at("restitution").get<double>() == door.restitution);
  CHECK(collide.at("solver").at("method") == "dem:liggghts-luding");
  CHECK(collide.at("dem").at("phases") == 4);
  const model::CollisionResult cont = engine::collide(c.law, c.scene, io::continuum(c.solver));
  CHECK(collide.at("continuum").at("restitution").get<double>() == cont.restitution);
  CHECK(cont.restitution != door.restitution);
  // The sweep: streamed through the engine's pipeline, on 1 and 3 threads alike.
  engine::SweepOptions one, three;
  one.threads = 1;
  three.threads = 3;
  const json a = app::sweep_result(c, one), b = app::sweep_result(c, three);
  CHECK(a == b);
  REQUIRE(a.at("points").size() == c.sweep_velocities.size());
  CHECK_FALSE(a.contains("sticking_windows"));
  model::Scene s = c.scene;
  s.approach_speed = c.sweep_velocities[2];
  CHECK(a.at("points")[2].at("restitution").get<double>() == engine::collide(c.law, s, c.solver).restitution);
}

TEST_CASE("dem: one limitForce switch; a start gap of whole steps gets both outcomes", "[io][results][dem]") {
  json in = base();
  in["impact"] = {{"velocity", 0.05}};
  in["contact"]["coefficientAdhesionStiffness"] = 0.0;
  in["dem"] = {{"code", "liggghts-luding"}, {"dt", 1e-6}};
  in["conventions"] = {{"limit_force", false}};
  const io::Needs n{.mass = true, .impact = true};
  CHECK_FALSE(io::parse_case(in, n).dem.limit_force);  // conventions.limit_force is the replay's too
  in["dem"]["limit_force"] = true;
  CHECK_THROWS_WITH(io::parse_case(in, n), Catch::Matchers::Contains("dem.limit_force") &&
                                               Catch::Matchers::Contains("conventions.limit_force"));
  in["dem"] = {{"code", "yade"}, {"dt", 1e-6}};
  in["conventions"]["limit_force"] = true;
  CHECK_THROWS_WITH(io::parse_case(in, n), Catch::Matchers::Contains("conventions.limit_force") &&
                                               Catch::Matchers::Contains("dem.code yade"));
  // 2e-5 m at 0.05 m/s and dt = 1e-6 s: 400 whole steps (the issue's example).
  in["conventions"]["limit_force"] = false;
  in["dem"] = {{"code", "liggghts-luding"}, {"dt", 1e-6}, {"start_gap", 2e-5}};
  const json j = app::collide_result(io::parse_case(in, n));
  REQUIRE(j.contains("notes"));
  const std::string note = j.at("notes").back();
  CHECK_THAT(note, Catch::Matchers::Contains("400 whole steps") && Catch::Matchers::Contains("on step 401"));
  // The two outcomes are the limits of the replay as the gap approaches 400 steps from below
  // (contact on step 400) and from above (on step 401): e moves smoothly with the phase
  // elsewhere, and jumps here.
  const io::Case cg = io::parse_case(in, n);
  auto e_at = [&](double steps) {
    engine::SolverConfig si = cg.solver;
    si.dem.setup.start_gap = steps * 0.05 * 1e-6;
    return engine::collide(cg.law, cg.scene, si).restitution;
  };
  double e400 = 0.0, e401 = 0.0;
  REQUIRE(std::sscanf(note.c_str() + note.find("e = "), "e = %lf if the contact is detected on step 400, %lf", &e400,
                      &e401) == 2);
  CHECK(e400 == Approx(e_at(400 - 1e-3)).margin(1e-5));
  CHECK(e401 == Approx(e_at(400 + 1e-3)).margin(1e-5));
  CHECK(std::fabs(e400 - e401) > 1e-4);
  in["dem"]["start_gap"] = 2.1e-5;  // 420 steps: still whole
  CHECK(app::collide_result(io::parse_case(in, n)).contains("notes"));
  in["dem"]["start_gap"] = 2.1025e-5;  // 420.5 steps
  const json off = app::collide_result(io::parse_case(in, n));
  for (const auto& t : off.value("notes", json::array())) CHECK(t.get<std::string>().find("whole steps") == std::string::npos);
}

TEST_CASE("curve with dem: one streamed point per routine call, the limit checked first", "[io][results][dem]") {
  json in = base();
  in.erase("sweep");
  in["path"] = {0.0, 1e-4, 2e-5, 6e-5};
  in["dem"] = {{"code", "mercurydpm"}, {"dt", 1e-6}, {"path_step", 1e-6}};
  const io::Case c = io::parse_case(in, io::Needs{.path = true});
  const json j = app::curve_result(c, 0);
  const json& pts = j.at("points");
  REQUIRE(pts.size() == 100 + 80 + 40);  // round(|b − a| / path_step) calls per leg
  // The code's routine along the path by hand, history committed per call (δ' = 0).
  dem::State st;
  const dem::Params p = io::dem_params(c);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = pts[i].at("overlap").get<double>();
    const dem::Force f = dem::contact_force(p, st, d, 0.0);
    st = f.next;
    CHECK(pts[i].at("force").get<double>() == f.force);
    CHECK(pts[i].at("delta_max").get<double>() == st.delta_max);
  }
  CHECK(pts[99].at("overlap").get<double>() == 1e-4);
  in["dem"]["path_step"] = 1e-12;  // 1.4e8 calls: refused before anything is written
  CHECK_THROWS_WITH(app::curve_result(io::parse_case(in, io::Needs{.path = true}), 0),
                    Catch::Matchers::Contains("more than 1e7 routine calls"));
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

TEST_CASE("dem_sweep_text: an oblique replay's CSV carries the oblique sweep's columns, head-on its own",
          "[io][results][dem]") {
  // Yade's oblique replay at 30 degrees, mu = 0.3 (docs/dialects.md "Oblique replays"): the CSV
  // goes on after restitution_max with the columns of the continuum oblique sweep (io/columns.hpp
  // kTangentialSweepColumns), each cell the JSON point's value.
  json in = base();
  in["contact"]["coefficientFriction"] = 0.3;
  in["impact"] = {{"velocity", 0.5}, {"angle_deg", 30}};
  in["dem"] = {{"code", "yade"}, {"steps_per_period", 30}};
  const io::Case c = io::parse_case(in, io::Needs{.mass = true, .impact = true, .sweep = true});
  REQUIRE_FALSE(c.scene.head_on());
  const json j = json::parse(io::dem_sweep_text(c, false, false));
  std::istringstream csv(io::dem_sweep_text(c, true, false));
  std::string line;
  std::getline(csv, line);
  CHECK(line + "\n" == io::kDemSweepCsvHeader.substr(0, io::kDemSweepCsvHeader.size() - 1) +
                           ",restitution_tangential,spin_out_i [rad/s],spin_out_j [rad/s]\n");
  std::size_t i = 0, stuck = 0;
  for (; std::getline(csv, line); ++i) {
    REQUIRE(i < j.at("points").size());
    const json& p = j.at("points")[i];
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (p.at("stuck").get<bool>()) {  // v = 1 m/s sticks here: empty cells, as the continuum's
      ++stuck;
      CHECK(p.at("restitution_tangential").is_null());
      CHECK(line.substr(line.size() - 3) == ",,,");  // getline drops the trailing empty cells
      continue;
    }
    REQUIRE(cells.size() == 12);
    const double et = p.at("restitution_tangential").get<double>();
    CHECK(std::strtod(cells[9].c_str(), nullptr) == et);
    CHECK(std::strtod(cells[10].c_str(), nullptr) == p.at("spin_out")[0].get<double>());
    CHECK(std::strtod(cells[11].c_str(), nullptr) == p.at("spin_out")[1].get<double>());
    // e_t is the replay's own (not the continuum's, not the head-on null).
    model::Scene s = c.scene;
    s.approach_speed = c.sweep_velocities[i];
    CHECK(et == engine::collide(c.law, s, c.solver).restitution_tangential);
  }
  CHECK(i == c.sweep_velocities.size());
  CHECK(stuck == 1);
  // Head-on: the nine columns, no tangential cells.
  in.erase("impact");
  const io::Case h = io::parse_case(in, io::Needs{.mass = true, .sweep = true});
  const std::string text = io::dem_sweep_text(h, true, false);
  CHECK(text.rfind(io::kDemSweepCsvHeader, 0) == 0);
  CHECK(text.find("restitution_tangential") == std::string::npos);
}
