// The parameter table drives validation and the echo (model/parameter_table.hpp, io/echo.hpp),
// and plot axes get SI prefixes (io/plot.hpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "io/case.hpp"
#include "io/echo.hpp"
#include "io/error.hpp"
#include "io/plot.hpp"
#include "model/parameter_table.hpp"

using namespace luding;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
json base() {
  return json::parse(R"({"bodies": [{"radius": 1e-3, "density": 2000}, {"radius": 2e-3, "density": 2000}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.05},
    "impact": {"velocity": 0.5}})");
}

std::string error_of(const json& j) {
  try {
    io::parse_case(j, io::Needs{.mass = true, .impact = true});
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("every law row of the table is checked at its domain's edges under its manual name", "[table]") {
  for (const auto& row : model::kParameters) {
    if (!row.field || row.free == model::Free::later) continue;  // gamma_n goes with e: tested in test_case
    const std::string path = std::string("contact.") + row.name;
    // Just outside the closed end, or at the open end: refused with the table's restriction.
    json below = base();
    below["contact"][row.name] = row.domain.lo_open ? row.domain.lo : row.domain.lo * (1 + 1e-9) - 1e-9;
    CHECK_THAT(error_of(below), Contains(path + ": must be"));
    json above = base();
    above["contact"][row.name] = row.domain.hi_open ? row.domain.hi : row.domain.hi * (1 + 1e-6) + 1e-6;
    CHECK_THAT(error_of(above), Contains(path + ": must be"));
  }
}

TEST_CASE("a row's symbol is accepted only where the table says so", "[table]") {
  json j = base();
  j["contact"]["mu"] = 0.5;  // coefficientFriction's symbol is not a contact key
  CHECK_THAT(error_of(j), Contains("contact.mu: unknown key"));
  j = base();
  j["contact"].erase("coefficientPlasticityDepth");
  j["contact"]["phi_f"] = 0.05;
  CHECK(error_of(j).empty());
}

TEST_CASE("to_json echoes the case's law, the solver and the pair, whoever calls it", "[table]") {
  io::Case c = io::parse_case(base(), io::Needs{.mass = true, .impact = true});
  json e = io::to_json(c);
  CHECK(e["contact"]["k1"] == 1000.0);
  CHECK(e["solver"]["method"] == "auto");  // without any command-line override (check and collide alike)
  CHECK(e["pair"]["m_eff"] == c.pair.m_eff);
  CHECK_FALSE(e["solver"].contains("dt"));
  c.law.k1 = 2000;  // a fitted law is echoed, not the parsed one
  c.solver.method = {engine::MethodFamily::verlet};
  e = io::to_json(c);
  CHECK(e["contact"]["k1"] == 2000.0);
  CHECK(e["contact"]["kp"] == 5000.0);
  CHECK(e["solver"]["dt"].get<double>() == Approx(M_PI * std::sqrt(c.pair.m_eff / 5000.0) / 50));  // model.md §6
}

TEST_CASE("SI prefixes put the largest value of an axis between 1 and 1000", "[plot]") {
  CHECK(std::string(io::si_prefix(3e-5).symbol) == "µ");
  CHECK(io::si_prefix(3e-5).factor == 1e-6);
  CHECK(std::string(io::si_prefix(1e-3).symbol) == "m");  // exactly 1 mN is 1 mN
  CHECK(std::string(io::si_prefix(0.9991).symbol) == "m");
  CHECK(std::string(io::si_prefix(5.0).symbol).empty());
  CHECK(std::string(io::si_prefix(0.0).symbol).empty());   // an all-zero axis stays unscaled
  CHECK(std::string(io::si_prefix(2e-14).symbol) == "p");  // below the table: the smallest prefix
}
