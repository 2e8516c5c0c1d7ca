// Which law fields each DEM input receives (dem/law.hpp): the routine's parameters take f0 and δc
// only where the code has them (has_f0, has_delta_c); an export takes f0 as given, so that the
// target can refuse or note it.
#include <catch2/catch.hpp>

#include <string>

#include "dem/exports.hpp"
#include "dem/law.hpp"

using namespace luding;

namespace {
model::LawParams law() {
  model::LawParams p;
  p.k1 = 100, p.kp = 500, p.kc = 50, p.phi_f = 0.05, p.a12 = 0.5;
  p.f0 = -1e-3, p.delta_c = 2e-5, p.gamma_n = 0.3;
  return p;
}
}  // namespace

TEST_CASE("has_f0 and has_delta_c: LIGGGHTS luding and Aspherix have f0, Aspherix alone the ramp", "[dem][law]") {
  static_assert(dem::has_f0(dem::Code::aspherix) && !dem::has_f0(dem::Code::yade));
  for (std::size_t i = 0; i < dem::code_names().size(); ++i) {
    const auto c = static_cast<dem::Code>(i);
    CAPTURE(dem::code_name(c));
    CHECK(dem::has_f0(c) == (c == dem::Code::liggghts_luding || c == dem::Code::aspherix));
    CHECK(dem::has_delta_c(c) == (c == dem::Code::aspherix));
  }
}

TEST_CASE("with_law(Params): the law's values, f0 and delta_c only where the code has them", "[dem][law]") {
  const model::LawParams p = law();
  for (std::size_t i = 0; i < dem::code_names().size(); ++i) {
    dem::Params in;
    in.code = static_cast<dem::Code>(i);
    in.a12 = 0.25, in.conv.limit_force = true, in.conv.adhesive_reset = model::AdhesiveReset::fixed_k2;
    const dem::Params out = dem::with_law(in, p);
    CAPTURE(dem::code_name(in.code));
    CHECK(out.k1 == p.k1);
    CHECK(out.kp == p.kp);
    CHECK(out.kc == p.kc);
    CHECK(out.phi_f == p.phi_f);
    CHECK(out.gamma_n == p.gamma_n);
    CHECK(out.f0 == (dem::has_f0(in.code) ? p.f0 : 0.0));
    CHECK(out.delta_c == (dem::has_delta_c(in.code) ? p.delta_c : 0.0));
    // What is the code's, not the law's, is kept.
    CHECK(out.code == in.code);
    CHECK(out.a12 == 0.25);
    CHECK(out.conv.limit_force);
    CHECK(out.conv.adhesive_reset == model::AdhesiveReset::fixed_k2);
  }
}

TEST_CASE("with_law(ExportInput): f0 as given, so a target without f0 refuses it", "[dem][law]") {
  dem::ExportInput in;
  in.target = "liggghts-hysteresis";
  in.m_eff = 1e-6, in.r_eff = 5e-4, in.radius = 1e-3, in.density = 2000;
  const dem::ExportInput out = dem::with_law(in, law());
  CHECK(out.k1 == 100);
  CHECK(out.kp == 500);
  CHECK(out.kc == 50);
  CHECK(out.phi_f == 0.05);
  CHECK(out.gamma_n == 0.3);
  CHECK(out.f0 == -1e-3);
  CHECK(out.target == "liggghts-hysteresis");
  CHECK(out.m_eff == 1e-6);
  CHECK_THROWS_WITH(dem::export_text(out), Catch::Matchers::Contains("no pull-off force f0"));
}

// The one row per code (dem::kCodes): looked up by its name, it is the row export_text and
// comment_marker use; each row's reset is the one its routine applies (docs/dialects.md: Singh's
// fixed k2 in MercuryDPM, LIGGGHTS luding and Yade, the consistent quadratic in hooke/hysteresis
// >= 3.0.5, none in 3.0.4 and Woo; Aspherix's from the input).
TEST_CASE("kCodes: one row per code, found by name, driving the export", "[dem][law]") {
  for (std::size_t i = 0; i < dem::code_names().size(); ++i) {
    const auto c = static_cast<dem::Code>(i);
    const dem::CodeTraits* row = dem::code_by_name(dem::code_name(c));
    REQUIRE(row != nullptr);
    CHECK(row->code == c);
    CHECK(std::string(dem::comment_marker(row->name)) == row->comment);
    dem::ExportInput in = dem::with_law(dem::ExportInput{}, law());
    in.f0 = 0.0;  // every target can hold it
    in.target = row->name;
    in.restitution = 0.8, in.mu = 0.5, in.density = 2500, in.radius = 1e-3, in.m_eff = 5e-6, in.r_eff = 5e-4;
    const std::string text = dem::export_text(in);
    // The writer of the row is that code's: its first line names the code's model.
    static const char* const kHeader[] = {"MercuryDPM", "`model luding`", ">= 3.0.5", "<= 3.0.4",
                                          "Aspherix",   "Yade",           "Woo"};
    const std::string first = text.substr(0, text.find('\n'));
    CAPTURE(first);
    CHECK(first.rfind(std::string(row->comment) + " ludingcal export: ", 0) == 0);
    CHECK(first.find(kHeader[i]) != std::string::npos);
    const bool singh = c == dem::Code::mercurydpm || c == dem::Code::liggghts_luding || c == dem::Code::yade;
    CHECK((row->reset == model::AdhesiveReset::fixed_k2) == singh);
    CHECK(row->reset_input == (c == dem::Code::aspherix));
  }
  CHECK(dem::code_by_name("lammps") == nullptr);  // an export target, not a replayed code
  CHECK(std::string(dem::comment_marker("lammps")) == "#");
}
