// The time step of an export (docs/dialects.md "Time step"): a fit of the continuum law is refused
// without --dt; with --dt the replayed shift in e is stated, and it shrinks as dt -> 0 (the
// replay converges to the continuum law); a dem fit exported at its own step and code states none.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/dem.hpp"
#include "io/error.hpp"
#include "io/export.hpp"
#include "model/time_step.hpp"

using namespace luding;
using nlohmann::json;

namespace {
io::ExportSource fit_source(bool dem) {
  json j = json::parse(R"({"bodies": [{"radius": 1e-3, "density": 2500}, {"radius": 1e-3, "density": 2500}],
    "contact": {"elasticStiffness": 1000, "coefficientMaxElasticStiffness": 5,
                "coefficientAdhesionStiffness": 0.5, "coefficientPlasticityDepth": 0.1,
                "coefficientRestitution": 0.9}})");
  if (dem) j["dem"] = {{"code", "liggghts-luding"}, {"dt", 5e-6}, {"phase", "average"}, {"phases", 8}};
  return io::ExportSource{io::parse_case(j, io::Needs{.mass = true}), true, {0.1, 0.5}, {NAN, NAN}};
}

// The largest |shift| of the stated lines "  v = … m/s: e A -> B (±S)".
double largest_shift(const std::vector<std::string>& lines) {
  double worst = 0.0;
  int n = 0;
  for (const std::string& l : lines) {
    const auto p = l.find(" (");
    if (l.rfind("  v = ", 0) != 0 || p == std::string::npos) continue;
    worst = std::fmax(worst, std::fabs(std::stod(l.substr(p + 2))));
    ++n;
  }
  CHECK(n == 2);  // one line per velocity of the source
  return worst;
}
}  // namespace

TEST_CASE("export of a continuum fit: t_c/50 without --dt, the shift shrinks with dt", "[io][export]") {
  const io::ExportSource s = fit_source(false);
  const double tc = model::contact_period(s.c.pair.m_eff, s.c.law.kp);
  CHECK(io::export_step(s, std::nullopt) == tc / io::kContinuumStepsPerPeriod);  // the step fit --export takes
  std::vector<std::string> at50;
  io::export_at(s, "liggghts-luding", std::nullopt, &at50);
  CHECK(!at50.empty());  // the shift at t_c/50 against the continuum law is stated
  CHECK_THROWS_AS(io::export_at(s, "yade", 0.0), io::InputError);
  CHECK_THROWS_AS(io::export_at(s, "yade", 1.0), io::InputError);  // above 2 sqrt(m*/kp)
  std::vector<std::string> coarse, fine;
  const std::string text = io::export_at(s, "liggghts-luding", tc / 10, &coarse);
  io::export_at(s, "liggghts-luding", tc / 400, &fine);
  CHECK(text.find("# the fit assumed the continuum law") != std::string::npos);
  CHECK(text.find("#   v = 0.1 m/s: e ") != std::string::npos);
  const double a = largest_shift(coarse), b = largest_shift(fine);
  INFO("largest shift at t_c/10 " << a << ", at t_c/400 " << b);
  CHECK(b < 1e-3);
  CHECK(b < 0.2 * a);
}

TEST_CASE("export of a dem fit: its own step and code state no shift, another code does", "[io][export]") {
  const io::ExportSource s = fit_source(true);
  std::vector<std::string> shift;
  const std::string text = io::export_at(s, "liggghts-luding", std::nullopt, &shift);
  CHECK(shift.empty());
  CHECK(text.find("the fit assumed dt = 5e-06 s (liggghts-luding replay): this export uses the same step.") !=
        std::string::npos);
  CHECK(text.find("timestep 5e-06\n") != std::string::npos);
  io::export_at(s, "yade", std::nullopt, &shift);  // Yade's one-step k2 lag moves e at the same dt
  CHECK(largest_shift(shift) > 0.0);
  io::export_at(s, "liggghts-luding", 2e-6, &shift);
  CHECK(largest_shift(shift) > 0.0);
}
