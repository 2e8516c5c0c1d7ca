// TARGET.json → fit inputs (src/io/target.hpp): bounds, targets, optimizer, the embedded case,
// placeholders for free parameters the case leaves out, and errors naming the JSON path.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/error.hpp"
#include "io/target.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
json base() {
  return json::parse(R"({
    "case": {"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 1e-3, "density": 2000}],
             "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                         "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.05,
                         "coefficientRestitution": 0.9, "contact_distance_factor": 1.0}},
    "free": {"k1": [100, 1e5], "phi_f": {"bounds": [1e-4, 0.5], "start": 0.1, "scale": "log"}},
    "targets": {"restitution": [{"velocity": 0.1, "value": 0.84, "sigma": 0.01}],
                "pull_off": [{"preload_force": 1e-3, "value": -2e-4, "sigma": 1e-5},
                             {"preload_overlap": 1e-5, "value": -1e-4, "sigma": 1e-5}],
                "contact_time": [{"velocity": 0.1, "value": 2.1e-4, "sigma": 1e-6}]},
    "optimizer": {"algorithm": "crs2+bobyqa", "max_evaluations": 500, "seed": 7}})");
}

std::string error_of(const json& j) {
  try {
    io::parse_target(j);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("a complete TARGET.json", "[target]") {
  const io::Target t = io::parse_target(base());
  REQUIRE(t.free.size() == 2);
  CHECK(t.free[0].param == fit::Param::k1);
  CHECK(t.free[0].lo == 100);
  CHECK(std::isnan(t.free[0].start));
  CHECK(t.free[1].param == fit::Param::phi_f);
  CHECK(t.free[1].start == 0.1);
  CHECK(t.free[1].scale == fit::Scale::log);
  CHECK(t.restitution.size() == 1);
  CHECK(t.pull_off.size() == 2);
  CHECK(t.pull_off[0].preload_force == 1e-3);
  CHECK(std::isnan(t.pull_off[0].preload_overlap));
  CHECK(t.pull_off[1].preload_overlap == 1e-5);
  CHECK(t.contact_time[0].value == 2.1e-4);
  CHECK(t.optimizer.algorithm == "crs2+bobyqa");
  CHECK(t.optimizer.max_evaluations == 500);
  CHECK(t.optimizer.seed == 7);
  // The case's values stay (a natural start); ratios and e are recorded so they follow k1.
  CHECK(t.c.law.k1 == 1000);
  CHECK(t.kp_ratio == 5);
  CHECK(t.kc_ratio == 0.5);
  CHECK(t.restitution_coefficient == 0.9);
  CHECK(t.truth.is_null());
}

TEST_CASE("free parameters the case leaves out get a placeholder and start from the box", "[target]") {
  json j = base();
  j["case"]["contact"].erase("elasticStiffness");
  j["case"]["contact"].erase("coefficientPlasticityDepth");
  j["free"]["kp"] = json::array({1.01e2, 1e7});
  j["case"]["contact"].erase("coefficientMaxElasticStiffness");
  const io::Target t = io::parse_target(j);
  CHECK(std::isnan(t.c.law.k1));
  CHECK(std::isnan(t.c.law.kp));
  CHECK(std::isnan(t.c.law.phi_f));
  CHECK(std::isnan(t.kp_ratio));  // kp is free: no ratio to follow
}

TEST_CASE("a TARGET's case without contact is an empty contact: the free parameters fill it", "[target]") {
  json j = base();
  j["case"].erase("contact");
  j["free"]["kp"] = json::array({1.01e2, 1e7});
  const io::Target t = io::parse_target(j);
  CHECK(std::isnan(t.c.law.k1));
  CHECK(std::isnan(t.c.law.kp));
  CHECK(std::isnan(t.c.law.phi_f));
  j["free"].erase("kp");  // kp is required and now neither given nor free: named, not "contact: missing"
  std::string message;
  try {
    io::parse_target(j);
  } catch (const io::InputError& e) {
    message = e.what();
  }
  CHECK_THAT(message, Contains("coefficientMaxElasticStiffness") && !Contains("case.contact: missing"));
}

TEST_CASE("malformed TARGET.json names the key", "[target]") {
  auto with = [](const char* pointer, json v) {
    json j = base();
    j[json::json_pointer(pointer)] = v;
    return j;
  };
  auto without = [](const char* key) {
    json j = base();
    j.erase(key);
    return j;
  };
  CHECK_THAT(error_of(without("free")), Contains("free: missing"));
  CHECK_THAT(error_of(without("targets")), Contains("targets: missing"));
  CHECK_THAT(error_of(without("case")), Contains("case: missing"));
  CHECK_THAT(error_of(with("/free", json::object())), Contains("free: must list at least one parameter"));
  CHECK_THAT(error_of(with("/free/k2", json::array({1, 2}))), Contains("free.k2: unknown key (did you mean \"k1\"?)"));
  CHECK_THAT(error_of(with("/free/k1", json::array({0, 2}))), Contains("free.k1: lower bound must be > 0, got 0"));
  CHECK_THAT(error_of(with("/free/k1", json::array({5, 2}))), Contains("free.k1: bounds must satisfy lo < hi"));
  CHECK_THAT(error_of(with("/free/k1", json::array({5}))), Contains("free.k1: must be [lo, hi]"));
  CHECK_THAT(error_of(with("/free/kc", json::array({-1, 2}))), Contains("free.kc: lower bound must be >= 0"));
  CHECK_THAT(error_of(with("/free/f0", json::array({-1, 1}))), Contains("free.f0: upper bound must be <= 0"));
  CHECK_THAT(error_of(with("/free/phi_f/start", 0.9)), Contains("free.phi_f.start: must lie inside the bounds"));
  // φf's box stays inside the contact key's domain (0, 10] (`ludingcal params`)
  CHECK_THAT(error_of(with("/free/phi_f", json::array({0.001, 20}))),
             Contains("free.phi_f: upper bound must be <= 10, got 20"));
  // a shortened key names the keys it begins
  CHECK_THAT(error_of(with("/targets/pull_off/0/preload", 1e-3)),
             Contains("targets.pull_off[0].preload: unknown key (did you mean \"preload_force\" or \"preload_overlap\"?)"));
  CHECK_THAT(error_of(with("/free/phi_f/bound", json::array({1, 2}))),
             Contains("free.phi_f.bound: unknown key (did you mean \"bounds\"?)"));
  CHECK_THAT(error_of(with("/targets/restitution/0/sigma", 0)),
             Contains("targets.restitution[0].sigma: must be > 0, got 0"));
  CHECK_THAT(error_of(with("/targets/restitution/0/velocity", "fast")),
             Contains("targets.restitution[0].velocity: must be a number"));
  CHECK_THAT(error_of(with("/targets/restitution/0/valeu", 1)),
             Contains("targets.restitution[0].valeu: unknown key (did you mean \"value\"?)"));
  CHECK_THAT(error_of(with("/targets/restitution", json::object())), Contains("targets.restitution: must be an array"));
  CHECK_THAT(error_of(with("/targets/pull_off/0/preload_overlap", 1e-5)),
             Contains("targets.pull_off[0]: give exactly one of preload_force and preload_overlap"));
  CHECK_THAT(error_of(with("/targets/contact_times", json::array())),
             Contains("targets.contact_times: unknown key (did you mean \"contact_time\"?)"));
  CHECK_THAT(error_of(with("/targets", json::object())), Contains("targets: no data"));
  CHECK_THAT(error_of(with("/optimizer/max_evaluations", 10.5)),
             Contains("optimizer.max_evaluations: must be an integer"));
  CHECK_THAT(error_of(with("/optimizer/seed", -1)), Contains("optimizer.seed: must be"));
  CHECK_THAT(error_of(with("/optimizer/algorithm", 3)), Contains("optimizer.algorithm: must be a non-empty string"));
  CHECK_THAT(error_of(with("/optimizer/max_evaluation", 3)),
             Contains("optimizer.max_evaluation: unknown key (did you mean \"max_evaluations\"?)"));
  CHECK_THAT(error_of(with("/truth/k3", 1)), Contains("truth.k3: unknown key"));
  CHECK_THAT(error_of(with("/tagrets", 1)), Contains("tagrets: unknown key (did you mean \"targets\"?)"));
  // The embedded case is parsed by parse_case, with its own paths under case.
  CHECK_THAT(error_of(with("/case/contact/coefficientMaxElasticStiffness", 0.8)),
             Contains("case.contact.coefficientMaxElasticStiffness: must be > 1, got 0.8"));
  CHECK_THAT(error_of(with("/case/bodies/0/density", json())), Contains("case.bodies[0].density"));
}
