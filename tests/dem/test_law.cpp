// Which law fields each DEM input receives (dem/law.hpp): the routine's parameters take f0 and δc
// only where the code has them (has_f0, has_delta_c); an export takes f0 as given, so that the
// target can refuse or note it.
#include <catch2/catch.hpp>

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
