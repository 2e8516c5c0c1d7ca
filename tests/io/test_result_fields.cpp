// The field table of the collision result (io/result_fields.hpp, issue 19 item 4) and what goes
// through it: the oblique rows (rebound_angle_deg, separation) of a rigid_body run in every JSON
// writer alike, none head-on; the sweep CSV's columns are table rows; sweep.angles (issue 22
// item 5) runs each angle at |v| cos θ and writes its angle first.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <string>

#include "engine/collide.hpp"
#include "io/case.hpp"
#include "app/results.hpp"
#include "io/json_stream.hpp"
#include "io/output.hpp"
#include "io/result_fields.hpp"
#include "io/result_stream.hpp"
#include "io/results.hpp"

using namespace luding;
using nlohmann::json;

namespace {
// cases/collide-oblique-rigid.json's pair with friction: two 1 mm spheres, rigid_body.
json rigid_case(double angle) {
  return json::parse(R"({
    "bodies": [{"radius": 0.001, "density": 2500}, {"radius": 0.001, "density": 2500}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                "coefficientAdhesionStiffness": 0, "coefficientPlasticityDepth": 0.05,
                "coefficientRestitution": 0.8, "coefficientFriction": 0.3},
    "conventions": {"kinematics": "rigid_body"},
    "impact": {"velocity": 0.5, "angle_deg": )" + std::to_string(angle) + "}}");
}
model::CollisionResult run(const io::Case& c) { return engine::collide(c.law, c.scene, c.solver); }
}  // namespace

TEST_CASE("field table: rows in key order, the sweep CSV's columns are its rows", "[result_fields]") {
  for (std::size_t i = 1; i < std::size(io::kResultFields); ++i)
    CHECK(std::strcmp(io::kResultFields[i - 1].key, io::kResultFields[i].key) < 0);
  for (std::size_t i = 1; i < std::size(io::kSeparationFields); ++i)
    CHECK(std::strcmp(io::kSeparationFields[i - 1].key, io::kSeparationFields[i].key) < 0);
  for (const io::CsvCell& c : io::kSweepCsvCells) CHECK(std::string(io::result_field(c.name).unit) == c.unit);
  CHECK(io::kSweepCsvHeader ==
        "velocity [m/s],restitution,stuck,contact_time [s],max_overlap [m],max_force [N],residual_overlap [m],"
        "exit_velocity [m/s]\n");  // docs/cli.md "sweep": unchanged by the table
}

TEST_CASE("rigid_body: the oblique rows in every JSON writer, none head-on", "[result_fields]") {
  const io::Case c = io::parse_case(rigid_case(60), io::Needs{.mass = true, .impact = true});
  REQUIRE(c.scene.kinematics == model::Kinematics::rigid_body);
  CHECK(c.scene.body_i.inertia == Approx(0.4 * c.scene.body_i.mass * 1e-6).epsilon(1e-15));
  const model::CollisionResult r = run(c);
  const json dom = io::collision_json(r, true);
  CHECK(dom.at("rebound_angle_deg").get<double>() == r.rebound_angle_deg);
  CHECK(dom.at("separation").at("normal_turn_deg").get<double>() == r.normal_turn_deg);
  CHECK(dom.at("separation").at("restitution").get<double>() == r.separation.restitution);
  CHECK(std::fabs(r.normal_turn_deg) > 0.1);  // the line of centres turned
  std::string text;
  io::JsonStream js(text);
  io::write_collision(js, r, true, nullptr);
  CHECK(text == dom.dump(2));
  std::string fast, general = "\n    ";
  io::JsonStream gs(general, 2);
  const double v = 0.5;
  io::write_collision(gs, r, false, &v);
  REQUIRE(io::append_sweep_point_json(fast, r, v, true));
  CHECK(fast == general);

  const model::CollisionResult h = run(io::parse_case(rigid_case(0), io::Needs{.mass = true, .impact = true}));
  const json head = io::collision_json(h, false);
  CHECK_FALSE(head.contains("rebound_angle_deg"));
  CHECK_FALSE(head.contains("separation"));
  CHECK_FALSE(head.contains("spin_out"));
  CHECK(head.at("restitution_tangential").is_null());
}

TEST_CASE("rigid_body, mu = 0: a zero spin is written 0 in every JSON writer, never -0.0", "[result_fields]") {
  // cases/collide-oblique-rigid.json (μ = 0, 80°): no tangential force, so both spins are zero;
  // the replay's products give them as −0.0, which the spin/oblique rows write as 0.
  json j = rigid_case(80);
  j["contact"]["coefficientFriction"] = 0;
  const model::CollisionResult r = run(io::parse_case(j, io::Needs{.mass = true, .impact = true}));
  REQUIRE(r.spin_out_i == 0.0);
  REQUIRE(r.spin_out_j == 0.0);
  const json dom = io::collision_json(r, false);
  CHECK_FALSE(std::signbit(dom.at("spin_out")[0].get<double>()));
  CHECK_FALSE(std::signbit(dom.at("spin_out")[1].get<double>()));
  std::string text, fast;
  io::JsonStream js(text);
  io::write_collision(js, r, false, nullptr);
  REQUIRE(io::append_sweep_point_json(fast, r, 0.5, true));
  for (const std::string& t : {text, fast, dom.dump(2)}) {
    INFO(t);
    CHECK(t.find("-0.0") == std::string::npos);
    CHECK(t.find("\"spin_out\"") != std::string::npos);
  }
  // Other rows are written as computed: the nonzero e_n has its sign and digits.
  CHECK(dom.at("restitution").get<double>() == r.restitution);
  CHECK(io::unsigned_zero(-0.0) == 0.0);
  CHECK_FALSE(std::signbit(io::unsigned_zero(-0.0)));
  CHECK(io::unsigned_zero(-1e-300) == -1e-300);
}

TEST_CASE("sweep.angles: each angle at |v| cos(angle), its angle written first", "[result_fields]") {
  json j = rigid_case(0);
  j.erase("impact");
  j["sweep"] = {{"angles", {20, 45, 70}}, {"speed", 1.0}};
  const io::Case c = io::parse_case(j, io::Needs{.mass = true, .sweep = true});
  REQUIRE(c.sweep_velocities.size() == 3);
  const json doc = app::sweep_result(c, engine::SweepOptions{});
  const json& pts = doc.at("points");
  REQUIRE(pts.size() == 3);
  CHECK(doc.at("sticking_windows").empty());
  for (std::size_t i = 0; i < 3; ++i) {
    const double a = c.sweep_angles.angles_deg[i];
    CHECK(pts[i].at("angle_deg").get<double>() == a);
    CHECK(pts[i].at("velocity").get<double>() == std::cos(a * M_PI / 180.0));
    model::Scene s = c.scene;
    s.angle_deg = a, s.approach_speed = c.sweep_velocities[i];
    const model::CollisionResult r = engine::collide(c.law, s, c.solver);
    CHECK(pts[i].at("restitution").get<double>() == r.restitution);
    CHECK(pts[i].at("rebound_angle_deg").get<double>() == r.rebound_angle_deg);
  }
  std::string csv;
  io::Output out = io::Output::in_memory(csv);
  engine::SweepOptions so;
  so.angles_deg = c.sweep_angles.angles_deg;
  io::stream_sweep({c.law, c.scene, c.sweep_velocities, c.solver, so, nullptr}, json::object(), true, out);
  out.commit();
  CHECK(csv.rfind(io::angle_sweep_csv_header(), 0) == 0);
  CHECK(csv.find("\n45,") != std::string::npos);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 4);
}
