// Several pairs fitted as one (fit/joint.cpp, issue 20 `shared`): noise-free data of three pairs
// made by the continuum forward model at a stated truth, fitted with φf shared; the joint DEM
// fit's bound on replay work; the names of the parameters in the joint fit's warnings.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "fit/joint.hpp"
#include "fit/material.hpp"
#include "io/case.hpp"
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

namespace {
// cases/fit-dem-liggghts.json at dem.dt = 1e-7 s (as the single fit's test in
// test_global_minimum.cpp): m* = 5.236e-6 kg, k1 >= m* (pi/(300 dt))^2 = 5.742e4 N/m keeps a
// contact within 300 replay steps; its free.k1 = [100, 1e5].
json dem_pair(double density = 2500) {
  json t = io::read_json_file(std::string(LUDINGCAL_CASES_DIR) + "/fit-dem-liggghts.json");
  t["case"]["dem"]["dt"] = 1e-7;
  for (auto& b : t["case"]["bodies"]) b["density"] = density;
  return t;
}
fit::Problem problem_of(const json& t) { return io::build_problem(io::parse_target(t)); }
// What the single fit of t does to its bounds (fit.cpp: resolve_bounds, then bound_replay_work).
fit::Problem single_bounded(const json& t, std::vector<std::string>& notes) {
  fit::Problem p = fit::resolve_bounds(problem_of(t));
  notes = fit::bound_replay_work(p);
  return p;
}
const fit::FreeParameter& free_k1(const fit::Problem& p) {
  for (const auto& f : p.free)
    if (f.param == fit::Param::k1) return f;
  throw std::logic_error("k1 not free");
}
}  // namespace

TEST_CASE("joint DEM fit: each pair's replay work is bounded as its single fit's", "[fit][joint][dem]") {
  std::vector<std::string> single_notes;
  const fit::Problem single = single_bounded(dem_pair(), single_notes);
  REQUIRE(free_k1(single).lo == Approx(5.742e4).epsilon(2e-3));
  REQUIRE(single_notes.size() == 1);
  // k1 of each pair its own (phi_f shared): each k1 coordinate narrowed as the single fit narrows
  // it, the note in that pair's block after its name.
  const std::vector<fit::Problem> two = {problem_of(dem_pair()), problem_of(dem_pair())};
  const fit::JointProblem own = fit::joint_problem(two, {{fit::Param::phi_f, {}}}, {"A-A", "A-wall"});
  for (std::size_t k = 0; k < 2; ++k) {
    for (std::size_t i = 0; i < own.params[k].size(); ++i)
      if (own.params[k][i] == fit::Param::k1) CHECK(own.problem.free.at(own.coords[k][i]).lo == free_k1(single).lo);
    REQUIRE(own.notes[k].size() == 1);
    CHECK(own.notes[k][0] == std::string(k ? "pair \"A-wall\": " : "pair \"A-A\": ") + single_notes[0]);
  }
  // k1 shared, pair 2 does not free it and is 1.5x heavier (its k1 >= 1.5 x 5.742e4): the shared
  // k1 takes the bound of the pair that only takes it.
  json heavy = dem_pair(1.5 * 2500.0);
  heavy["free"].erase("k1");
  heavy["case"]["contact"]["elasticStiffness"] = 1000;  // replaced by the shared value
  std::vector<std::string> heavy_notes;
  json heavy_free = dem_pair(1.5 * 2500.0);
  const double heavy_lo = free_k1(single_bounded(heavy_free, heavy_notes)).lo;
  CHECK(heavy_lo == Approx(1.5 * free_k1(single).lo));
  const fit::JointProblem taken = fit::joint_problem({problem_of(dem_pair()), problem_of(heavy)}, {{fit::Param::k1, {}}});
  CHECK(taken.problem.free.at(0).lo == heavy_lo);
  // No admissible k1: refused as the single fit, naming the pair.
  json narrow = dem_pair();
  narrow["free"]["k1"] = json::array({100, 1000});
  narrow["free"]["kp"] = json::array({101, 5000});
  CHECK_THROWS_WITH(fit::joint_problem({problem_of(dem_pair()), problem_of(narrow)}, {{fit::Param::phi_f, {}}}),
                    Catch::Contains("pairs[1].free.k1: every k1 up to 1000 N/m needs more than 300"));
}

TEST_CASE("joint DEM fit at a fixed steps_per_period: each pair's kp/k1 limited as its single fit's", "[fit][joint][dem]") {
  // dt = pi sqrt(m*/kp)/N with N = 20: kp/k1 <= (2 x 300/20 - 1)^2 = 841 (fit.cpp).
  json t = dem_pair();
  t["case"]["dem"].erase("dt");
  t["case"]["dem"]["steps_per_period"] = 20;
  std::vector<std::string> notes;
  const fit::Problem single = single_bounded(t, notes);
  REQUIRE(single.max_kp_ratio == Approx(841.0));
  const fit::JointProblem j = fit::joint_problem({problem_of(t), problem_of(t)}, {{fit::Param::k1, {}}});
  for (const fit::Problem& p : j.pairs) CHECK(p.max_kp_ratio == single.max_kp_ratio);
}

TEST_CASE("joint fit: the warnings that name a parameter say which pair's", "[fit][joint]") {
  const io::Target a = synthetic(pair_target(1e-3, 2500, 1000, {0.1, 1.0}, true));
  const io::Target b = synthetic(pair_target(1e-3, 2500, 2000, {0.3, 1.5}, true));
  // Pair B-B's k1 box [5000, 1e5] lies above its truth 3000: the fit ends on its lower bound.
  json bb = pair_target(1e-3, 2500, 3000, {0.2, 0.8}, true);
  bb["free"]["k1"] = {5000.0, 1e5};
  const io::Target c = synthetic(bb);
  const std::vector<fit::Problem> p = {io::build_problem(a), io::build_problem(b), io::build_problem(c)};
  const fit::JointProblem j = fit::joint_problem(p, {{fit::Param::phi_f, {0, 1}}}, {"A-A", "A-wall", "B-B"});
  REQUIRE(j.problem.names.size() == j.problem.free.size());
  CHECK(fit::free_name(j.problem, 0) == "phi_f shared by \"A-A\", \"A-wall\"");
  CHECK(fit::free_name(j.problem, 1) == "k1 of pair \"A-A\"");
  CHECK(fit::free_name(j.problem, 2) == "k1 of pair \"A-wall\"");
  CHECK(fit::free_name(j.problem, 4) == "phi_f of pair \"B-B\"");
  // Shared by all: its symbol; a single fit: every symbol as before.
  CHECK(fit::free_name(fit::joint_problem(p, {{fit::Param::phi_f, {}}}).problem, 0) == "phi_f");
  CHECK(fit::free_name(p[0], 0) == "k1");
  // The fit: B-B's k1 on its bound, and the warning says whose k1.
  const fit::FitResult r = fit::fit(j.problem, io::fit_options(a.optimizer));
  bool named = false;
  for (const auto& w : r.warnings) {
    INFO(w);
    if (w.rfind("on bound: ", 0) == 0) CHECK(w.find(" of pair \"") != std::string::npos);
    named |= w.rfind("on bound: k1 of pair \"B-B\" = 5000 is at its lower bound", 0) == 0;
  }
  CHECK(named);
}
