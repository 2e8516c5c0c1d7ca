// Free parameters and their unit-cube coordinates (src/fit/parameters.hpp).
#include <catch2/catch.hpp>

#include "fit/parameters.hpp"

using namespace luding::fit;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
FreeParameter free_param(Param p, double lo, double hi, double start = NAN) {
  FreeParameter f;
  f.param = p;
  f.lo = lo;
  f.hi = hi;
  f.start = start;
  return f;
}
}  // namespace

TEST_CASE("symbols map to LawParams fields", "[parameters]") {
  luding::model::LawParams law;
  for (Param p : {Param::k1, Param::kp, Param::kc, Param::phi_f, Param::f0}) {
    REQUIRE(param_from_symbol(param_symbol(p)) == p);
    set(law, p, 1.0 + static_cast<double>(p.row()));  // rows 0..4 of the table
  }
  CHECK(law.k1 == 1.0);
  CHECK(law.kp == 2.0);
  CHECK(law.kc == 3.0);
  CHECK(law.phi_f == 4.0);
  CHECK(law.f0 == 5.0);
  CHECK(param_from_symbol("gamma_n") ==
        Param::gamma_n);  // fittable since the fit sets gamma_n and e  // Free::later: not fittable yet
}

TEST_CASE("the fittable parameters are exactly the table's Free::yes rows, by symbol or manual name", "[parameters]") {
  std::size_t yes = 0;
  for (std::size_t i = 0; i < luding::model::kParameterCount; ++i) {
    const auto& row = luding::model::kParameters[i];
    const auto by_symbol = param_from_symbol(row.symbol);
    CHECK(by_symbol.has_value() == (row.free == luding::model::Free::yes));
    if (!by_symbol) continue;
    ++yes;
    CHECK(by_symbol->row() == i);
    CHECK(param_from_symbol(row.name) == by_symbol);  // coefficientPlasticityDepth -> phi_f
  }
  CHECK(fittable().size() == yes);
  CHECK(param_symbol(*param_from_symbol("coefficientPlasticityDepth")) == std::string("phi_f"));
}

TEST_CASE("the table's fit scale: e is linear on 0.05 < e <= 1 whatever its span", "[parameters]") {
  CHECK(default_scale(Param::e, 0.1, 1.0) == Scale::linear);  // by the bounds it would be log
  CHECK(default_scale(Param::k1, 0.1, 1.0) == Scale::log);
  CHECK(default_scale(Param::kc, 0.0, 1.0) == Scale::shifted_log);
}

TEST_CASE("default scales: log over decades, shifted log from 0, else linear", "[parameters]") {
  CHECK(default_scale(100, 1e5) == Scale::log);
  CHECK(default_scale(0, 1e5) == Scale::shifted_log);
  CHECK(default_scale(0.01, 0.05) == Scale::linear);
  CHECK(default_scale(-1e-3, 0) == Scale::linear);
}

TEST_CASE("coordinates are exact at the bounds and invert inside", "[parameters]") {
  for (const auto& f : {free_param(Param::k1, 100, 1e5), free_param(Param::kc, 0, 1e5), free_param(Param::f0, -1e-3, 0),
                        free_param(Param::phi_f, 0.01, 0.05)}) {
    const Coordinate c(f);
    CHECK(c.to_physical(0.0) == f.lo);  // kc pinned at 0 must be exactly cohesionless
    CHECK(c.to_physical(1.0) == f.hi);
    CHECK(c.to_unit(f.lo) == 0.0);
    CHECK(c.to_unit(f.hi) == 1.0);
    for (double u : {0.1, 0.37, 0.9}) {
      CHECK_THAT(c.to_unit(c.to_physical(u)), WithinRel(u, 1e-12));
      // dx/du against a central difference (truncation ~h² = 1e-12 relative).
      const double h = 1e-6;
      const double fd = (c.to_physical(u + h) - c.to_physical(u - h)) / (2 * h);
      CHECK_THAT(c.dx_du(u), WithinRel(fd, 1e-7));
    }
  }
  // log: u = 1/3 of three decades is one decade up.
  CHECK_THAT(Coordinate(free_param(Param::k1, 100, 1e5)).to_physical(1.0 / 3.0), WithinRel(1000.0, 1e-13));
}

TEST_CASE("bounds outside a parameter's domain are rejected with the key", "[parameters]") {
  CHECK_THROWS_WITH(Coordinate(free_param(Param::k1, 0, 1e5)), Contains("free.k1: lower bound must be > 0"));
  CHECK_THROWS_WITH(Coordinate(free_param(Param::kc, -1, 1e5)), Contains("free.kc: lower bound must be >= 0"));
  CHECK_THROWS_WITH(Coordinate(free_param(Param::f0, -1, 1)), Contains("free.f0: upper bound must be <= 0"));
  CHECK_THROWS_WITH(Coordinate(free_param(Param::kp, 10, 5)), Contains("free.kp: bounds must be finite with lo < hi"));
  CHECK_THROWS_WITH(Coordinate(free_param(Param::phi_f, 0.01, 0.1, 0.5)), Contains("free.phi_f: start 0.5 is outside"));
}

TEST_CASE("kp <= k1 is repaired onto the feasible side and measured", "[parameters]") {
  luding::model::LawParams law;
  law.k1 = 100;
  law.kp = 50;
  const double v = repair_kp(law);
  CHECK_THAT(v, WithinRel(std::log(2.0 * (1 + 1e-6)), 1e-12));  // ln(k1 (1 + 1e-6) / kp)
  CHECK(law.kp > law.k1);
  law.kp = 500;
  CHECK(repair_kp(law) == 0.0);
  CHECK(law.kp == 500);
}
