// Pull-off (model.md eq. 5): the most negative force on the way out after a preload is
// f0 − kc δmin(δmax); checked against the curve walker's minimum along [0, δpre, 0].
#include <catch2/catch.hpp>

#include <algorithm>

#include "engine/curve.hpp"
#include "engine/pull_off.hpp"
#include "model/law.hpp"
#include "section5.hpp"

using namespace luding;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using luding::testing::table;  // model.md §5 (tests/section5.hpp)

namespace {
double curve_minimum(const model::LawParams& p, double dpre) {
  const auto c = engine::quasi_static_curve(p, {0, dpre, 0});
  double m = 0;
  for (const auto& v : c.vertices) m = std::min(m, v.force);
  return m;
}
}  // namespace

TEST_CASE("pull-off after a preload overlap matches the curve", "[pull_off]") {
  for (double f0 : {0.0, -0.3}) {
    model::LawParams p = table();
    p.f0 = f0;
    for (double d : {0.005, 0.02, 0.03125, 0.05}) {
      INFO("f0 = " << f0 << " dpre = " << d);
      CHECK_THAT(engine::pull_off(p, {NAN, d}), WithinAbs(curve_minimum(p, d), 1e-12));
    }
  }
  // §5: after loading to δ* the pull-off is −kc δmin* = −100/48.
  CHECK_THAT(engine::pull_off(table(), {NAN, 0.03125}), WithinRel(-100.0 / 48.0, 1e-13));
}

TEST_CASE("preload force inverts the loading line and the kp line", "[pull_off]") {
  model::LawParams p = table();
  p.f0 = -0.5;
  // Below δ*: k1 δ + f0 = P.
  CHECK_THAT(engine::preload_overlap(p, {1.5, NAN}), WithinRel(0.02, 1e-14));
  // Beyond δ* (kp_line): kp (δ − δ0*) + f0 = P with δ0* = 0.025.
  CHECK_THAT(engine::preload_overlap(p, {500 * (0.04 - 0.025) - 0.5, NAN}), WithinRel(0.04, 1e-13));
  p.conv.above_plastic_limit = model::AbovePlasticLimit::k1_unbounded;
  CHECK_THAT(engine::preload_overlap(p, {3.5, NAN}), WithinRel(0.04, 1e-14));
  CHECK_THROWS_AS(engine::preload_overlap(p, {-0.6, NAN}), std::invalid_argument);
}

TEST_CASE("no adhesion: pull-off is f0 (or 0)", "[pull_off]") {
  model::LawParams p = table();
  p.kc = 0;
  CHECK(engine::pull_off(p, {NAN, 0.02}) == 0.0);
  p.f0 = -0.2;
  CHECK(engine::pull_off(p, {NAN, 0.02}) == -0.2);
}
