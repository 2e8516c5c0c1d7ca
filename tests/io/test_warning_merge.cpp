// One line per kind of warning (io/warning_merge.hpp, docs/fit.md "Warnings").
#include <catch2/catch.hpp>

#include "io/warning_merge.hpp"

using luding::io::merge_warnings;

TEST_CASE("warnings: the same check at several data is one line listing them", "[io][warnings]") {
  const std::vector<std::string> w{
      "yade at v = 0.05 m/s: e spreads by 0.232 over the start phases, more than sigma = 0.02",
      "poor fit: reduced chi^2 = 74 with 4 degrees of freedom",
      "yade at v = 0.1 m/s: e spreads by 0.232 over the start phases, more than sigma = 0.02",
      "yade at v = 5 m/s: e spreads by 0.0324 over the start phases, more than sigma = 0.02"};
  const auto m = merge_warnings(w);
  REQUIRE(m.size() == 2);
  // First differing number: every value in order; later ones: their range; equal ones once.
  CHECK(m[0] ==
        "yade at v = 0.05, 0.1, 5 m/s: e spreads by 0.0324 to 0.232 over the start phases, more than "
        "sigma = 0.02");
  CHECK(m[1] == w[1]);  // a group of one is the warning itself
}

TEST_CASE("warnings: words with digits are text, different texts never merge", "[io][warnings]") {
  const std::vector<std::string> w{"local search restart_3 ended at 1.5",
                                   "local search restart_4 ended at 2.5",
                                   "on bound: kc = 0",
                                   "on bound: f0 = 0",
                                   "units: m^3 of 1e-05",
                                   "units: m^3 of -2e+03"};
  const auto m = merge_warnings(w);
  REQUIRE(m.size() == 5);
  CHECK(m[0] == w[0]);
  CHECK(m[1] == w[1]);
  CHECK(m[2] == w[2]);
  CHECK(m[3] == w[3]);
  CHECK(m[4] == "units: m^3 of 1e-05, -2e+03");
  CHECK(merge_warnings({}).empty());
}

TEST_CASE("warnings: the velocity names the datum even when another number differs first", "[io][warnings]") {
  const auto m = merge_warnings({"code at this dt: 6 steps per contact at v = 0.1 m/s (fewer than 10)",
                                 "code at this dt: 7 steps per contact at v = 0.3 m/s (fewer than 10)"});
  REQUIRE(m.size() == 1);
  CHECK(m[0] == "code at this dt: 6 to 7 steps per contact at v = 0.1, 0.3 m/s (fewer than 10)");
}

TEST_CASE("warnings: a joint fit's pairs never merge, their names are text", "[io][warnings]") {
  // fit/joint.cpp names a pair's own parameter after its pair; names with digits ("1-2", types)
  // stay text, so the warnings of two pairs stay two lines, each saying whose k1.
  const std::vector<std::string> w{"on bound: k1 of pair \"1-1\" = 5000 is at its lower bound",
                                   "on bound: k1 of pair \"1-2\" = 5000 is at its lower bound",
                                   "on bound: k1 of pair \"A-wall\" = 100 is at its lower bound",
                                   "on bound: k1 of pair \"A-wall\" = 200 is at its lower bound"};
  const auto m = merge_warnings(w);
  REQUIRE(m.size() == 3);
  CHECK(m[0] == w[0]);
  CHECK(m[1] == w[1]);
  CHECK(m[2] == "on bound: k1 of pair \"A-wall\" = 100, 200 is at its lower bound");  // numbers outside still merge
}
