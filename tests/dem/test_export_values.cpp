// Issue 21: exports write the values the user gave, bit for bit (e never through γn and back),
// and Woo's derived `young` stays finite and gives back kp to an ulp over the radius range.
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dem/damping.hpp"
#include "dem/exports.hpp"
#include "io/case.hpp"
#include "io/dem.hpp"

using namespace luding;
using nlohmann::json;

namespace {
io::Case pair_case(double e, double r1, double r2) {
  const json j = {{"bodies", {{{"radius", r1}, {"density", 2500}}, {{"radius", r2}, {"density", 2500}}}},
                  {"contact",
                   {{"elasticStiffness", 1000},
                    {"coefficientMaxElasticStiffness", 5},
                    {"coefficientAdhesionStiffness", 0.5},
                    {"coefficientPlasticityDepth", 0.05},
                    {"coefficientRestitution", e}}}};
  return io::parse_case(j, io::Needs{.mass = true});
}
}  // namespace

TEST_CASE("an export carries the restitution coefficient the case gave, bit for bit", "[dem][export]") {
  // e values whose round trip e → γn (eq. 10) → e was off by 1-6 ulp before.
  for (double e : {0.1, 0.3, 0.7, 0.9, 0.123456789012345678, 0.0500000000000001}) {
    const io::Case c = pair_case(e, 1e-3, 1e-3);
    CHECK(io::export_input(c, "liggghts-luding").restitution == e);
    for (const char* code : {"liggghts-luding", "liggghts-hysteresis", "aspherix", "mercurydpm"}) {
      const std::string text = dem::export_text(io::export_input(c, code));
      char shortest[32];
      std::snprintf(shortest, sizeof shortest, "%.15g", e);  // num() of exports.cpp: %.15g when it reads back,
      if (std::strtod(shortest, nullptr) != e) std::snprintf(shortest, sizeof shortest, "%.17g", e);  // else %.17g
      CHECK(text.find(shortest) != std::string::npos);
    }
  }
  // A law whose γn no longer comes from the given e (a refitted k1) exports e of eq. (10).
  io::Case refit = pair_case(0.5, 1e-3, 1e-3);
  refit.law.k1 *= 2.0;
  CHECK(io::export_input(refit, "mercurydpm").restitution != 0.5);
}

TEST_CASE("Woo young is finite and gives back kp within an ulp over radii 1e-12 to 1e6", "[dem][export]") {
  const double kp = 5000.0;
  for (double r1 : {1e-12, 1e-9, 1e-3, 1.0, 1e6})
    for (double r2 : {1e-12, 1e-9, 1e-3, 1.0, 1e6}) {
      const double young = dem::woo_young(kp, r1, r2);
      REQUIRE(std::isfinite(young));
      // Woo's own inverse (Luding.cpp: k = young π r²/(l1 + l2)) in long double.
      const long double r = std::fmin(r1, r2);
      const double back = static_cast<double>(young * 3.141592653589793238462643383279502884L * r * r /
                                              (static_cast<long double>(r1) + r2));
      CHECK(std::fabs(back - kp) <= 2.0 * kp * DBL_EPSILON);  // one rounding each way
      // The export of that pair states exactly this young (body 1 = l1, body 2 = l2), never
      // one from l2 = r* r/(r − r*), which cancels (3.3 % off at 1e-9/1e6, inf at 1e-12/1e6).
      const io::Case c = pair_case(0.9, r1, r2);
      const std::string text = dem::export_text(io::export_input(c, "woo"));
      const std::size_t at = text.find("young=");
      REQUIRE(at != std::string::npos);
      CHECK(std::strtod(text.c_str() + at + 6, nullptr) == dem::woo_young(c.law.kp, r1, r2));
    }
}
