// Several pairs fitted as one (fit/joint.cpp, issue 20 `shared`): noise-free data of three pairs
// made by the continuum forward model at a stated truth, fitted with φf shared.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "fit/joint.hpp"
#include "io/fit_problem.hpp"
#include "io/target.hpp"

using namespace luding;
using nlohmann::json;

namespace {
// Truth: φf = 0.08 for every pair, kp/k1 = 5, kc/k1 = 0.5, e = 0.9; k1 per pair as given.
// Restitution alone sees k1 φf² only (with kp/k1, kc/k1 and e fixed): a contact time fixes k1.
json pair_target(double radius, double density, double k1, const std::vector<double>& v, bool free_phi,
                 bool contact_time = true) {
  json t = {{"case",
             {{"bodies", {{{"radius", radius}, {"density", density}}, {{"radius", radius}, {"density", density}}}},
              {"contact",
               {{"elasticStiffness", k1},
                {"coefficientMaxElasticStiffness", 5.0},
                {"coefficientAdhesionStiffness", 0.5},
                {"coefficientPlasticityDepth", 0.08},
                {"coefficientRestitution", 0.9}}}}},
            {"free", {{"k1", {100.0, 1e5}}}},
            {"targets", {{"restitution", json::array()}}},
            {"optimizer", {{"seed", 1}}}};
  if (free_phi) t["free"]["phi_f"] = {0.001, 0.5};
  for (double x : v) t["targets"]["restitution"].push_back({{"velocity", x}, {"value", 0.5}, {"sigma", 0.01}});
  if (contact_time) t["targets"]["contact_time"] = {{{"velocity", v.front()}, {"value", 1e-4}, {"sigma", 1e-6}}};
  return t;
}

// The data replaced by the model's values at the case's (true) parameters; then the case's k1 and
// φf moved off the truth, so that the fit starts elsewhere.
io::Target synthetic(json t) {
  const fit::Problem truth = io::build_problem(io::parse_target(t));
  for (const auto& r : truth.residuals)
    t["targets"][fit::quantity_name(r->datum().target)][std::size_t(r->datum().index)]["value"] = r->model(truth.base);
  t["case"]["contact"]["elasticStiffness"] = 10000.0;
  t["case"]["contact"]["coefficientPlasticityDepth"] = 0.2;
  return io::parse_target(t);
}
}  // namespace

TEST_CASE("joint fit: phi_f shared by three pairs, each its own k1, the truth recovered", "[fit][joint]") {
  const std::vector<double> k1 = {1000.0, 3000.0, 2000.0};
  // Pair 3 does not free φf and has restitution data only: alone it would fix k1 φf², not k1; with
  // the shared φf of pairs 1 and 2 its k1 is determined.
  const std::vector<io::Target> ts = {
      synthetic(pair_target(1e-3, 2500, k1[0], {0.05, 0.3, 1.0, 2.0}, true)),
      synthetic(pair_target(2e-3, 7800, k1[1], {0.1, 0.5, 1.5}, true)),
      synthetic(pair_target(1.5e-3, 4000, k1[2], {0.2, 0.8}, false, false))};
  std::vector<fit::Problem> problems;
  for (const auto& t : ts) problems.push_back(io::build_problem(t));
  const fit::JointProblem j = fit::joint_problem(problems, {{fit::Param::phi_f, {}}});
  REQUIRE(j.problem.free.size() == 4);  // φf once, then k1 of each pair
  REQUIRE(j.notes.size() == 3);
  CHECK(j.notes[0].empty());
  CHECK(j.notes[1].empty());
  REQUIRE(j.notes[2].size() == 1);
  CHECK(j.notes[2][0].find("pair 3 does not free phi_f") != std::string::npos);
  const fit::FitResult r = fit::fit(j.problem, io::fit_options(ts[0].optimizer));
  CHECK(r.converged);
  CHECK(r.objective < 1e-8);
  CHECK(r.values[0] == Approx(0.08).epsilon(1e-5));
  const std::vector<fit::FitResult> parts = fit::split_result(j, r);
  REQUIRE(parts.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(parts[k].law.phi_f == r.values[0]);  // the shared value in every block
    CHECK(parts[k].law.k1 == Approx(k1[k]).epsilon(1e-5));
    CHECK(parts[k].law.kp == Approx(5.0 * parts[k].law.k1).epsilon(1e-12));  // the pair's own fixed ratio
    CHECK(parts[k].residuals.size() == ts[k].restitution.size() + ts[k].contact_time.size());
    REQUIRE(parts[k].params.front() == fit::Param::phi_f);
    CHECK(parts[k].profiles.intervals.size() == parts[k].params.size());
    CHECK(parts[k].uncertainty.std.size() == parts[k].params.size());
  }
  CHECK(parts[2].params.size() == 2);  // φf (shared) and its own k1
  // The joint objective is the sum of the pairs' own χ².
  CHECK(parts[0].objective + parts[1].objective + parts[2].objective == Approx(r.objective).margin(1e-12));
}

TEST_CASE("joint fit: phi_f shared by pairs 1 and 2 only, pair 3 fits its own", "[fit][joint]") {
  const std::vector<io::Target> ts = {synthetic(pair_target(1e-3, 2500, 1000, {0.05, 0.3, 1.0, 2.0}, true)),
                                      synthetic(pair_target(2e-3, 7800, 3000, {0.1, 0.5, 1.5}, true)),
                                      synthetic(pair_target(1.5e-3, 4000, 2000, {0.1, 0.5, 1.5}, true))};
  std::vector<fit::Problem> problems;
  for (const auto& t : ts) problems.push_back(io::build_problem(t));
  const fit::JointProblem j = fit::joint_problem(problems, {{fit::Param::phi_f, {0, 1}}});
  REQUIRE(j.problem.free.size() == 5);  // φf of pairs 1-2, k1, k1, then pair 3's k1 and φf
  CHECK(j.coords[2] == std::vector<std::size_t>{3, 4});
  CHECK(j.params[2] == std::vector<fit::Param>{fit::Param::k1, fit::Param::phi_f});
  const fit::FitResult r = fit::fit(j.problem, io::fit_options(ts[0].optimizer));
  CHECK(r.converged);
  const std::vector<fit::FitResult> parts = fit::split_result(j, r);
  CHECK(parts[0].law.phi_f == parts[1].law.phi_f);
  CHECK(parts[0].law.phi_f == Approx(0.08).epsilon(1e-5));
  CHECK(parts[2].law.phi_f == Approx(0.08).epsilon(1e-5));  // its own coordinate, its own data
  CHECK(parts[2].law.phi_f != parts[0].law.phi_f);
  CHECK(parts[2].law.k1 == Approx(2000).epsilon(1e-5));
}

TEST_CASE("joint fit: a shared symbol free in no pair, or with disjoint bounds, is refused naming shared", "[fit][joint]") {
  const io::Target a = synthetic(pair_target(1e-3, 2500, 1000, {0.1, 1.0}, true));
  const io::Target b = synthetic(pair_target(1e-3, 2500, 1000, {0.1, 1.0}, false));
  const std::vector<fit::Problem> p = {io::build_problem(a), io::build_problem(b)};
  CHECK_THROWS_WITH(fit::joint_problem(p, {{fit::Param::kc, {}}}), Catch::Contains("shared[0]: \"kc\" is free in none of its pairs"));
  CHECK_THROWS_WITH(fit::joint_problem(p, {{fit::Param::phi_f, {}}, {fit::Param::phi_f, {1}}}),
                    Catch::Contains("shared[1]: pair 2 shares phi_f already in shared[0]"));
  json c = pair_target(1e-3, 2500, 1000, {0.1, 1.0}, true);
  c["free"]["phi_f"] = {0.6, 0.9};
  const std::vector<fit::Problem> q = {p[0], io::build_problem(synthetic(c))};
  CHECK_THROWS_WITH(fit::joint_problem(q, {{fit::Param::phi_f, {}}}), Catch::Contains("shared[0]: \"phi_f\" has no bounds common"));
}
