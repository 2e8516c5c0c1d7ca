// residual_overlap of a replay (docs/dialects.md "Replay results"): δ0 of the code's line for the
// history it holds when the contact ends, model.md eq. (3) as each code forms the line.
#include <catch2/catch.hpp>

#include "scenes.hpp"
#include "engine/replay.hpp"

using namespace luding::dem;

TEST_CASE("residual overlap: (1 - k1/k2) delta_max of the replay's own peak (no reset, kc = 0)", "[dem][replay]") {
  // kc = 0, φf large enough that δmax < δ*: every code's line is k2 (δ − δ0) with the ramp
  // k2 = k1 + (kp − k1) δmax/δ* and δ0 = (1 − k1/k2) δmax (eq. 3); δmax is the largest step overlap.
  for (Code c : {Code::mercurydpm, Code::liggghts_luding, Code::liggghts_hysteresis, Code::liggghts_hysteresis_304,
                 Code::aspherix, Code::woo}) {
    const Scene s = make_scene("r", c, 1e4, 5, 0.0, 0.5, 0, 0.8, 1.0, 1e-7, 0);
    const ReplayResult r = luding::engine::replay_result(s.setup);
    const double ds = delta_star(s.setup.law);
    REQUIRE(r.max_overlap < ds);
    const double k1 = s.setup.law.k1, k2 = k1 + (s.setup.law.kp - k1) * r.max_overlap / ds;
    INFO(code_name(c));
    CHECK(r.residual_overlap == Approx((1.0 - k1 / k2) * r.max_overlap).epsilon(1e-12));
  }
}

TEST_CASE("residual overlap: Yade reports its DeltNull; beyond delta* the kp line's (1 - k1/kp) delta*",
          "[dem][replay]") {
  const Scene y = make_scene("y", Code::yade, 1e4, 5, 0.0, 0.5, 0, 0.8, 1.0, 1e-7, 0);
  const ReplayResult ry = luding::engine::replay_result(y.setup);
  // DeltNull = min((1 − k1/k2) DeltMax, φf a12) with k2 from the step before the peak (one-step lag):
  // within the few-step lag of the peak, eq. (3) to 1e-4.
  const double ds = delta_star(y.setup.law), k1 = y.setup.law.k1;
  const double k2 = k1 + (y.setup.law.kp - k1) * ry.max_overlap / ds;
  CHECK(ry.residual_overlap == Approx((1.0 - k1 / k2) * ry.max_overlap).epsilon(1e-4));
  // φf small: δmax > δ*, the LIGGGHTS line kp (δ − δ*) + k1 δ* is zero at (1 − k1/kp) δ*.
  const Scene l = make_scene("l", Code::liggghts_luding, 1e4, 5, 0.0, 0.001, 0, 0.8, 1.0, 1e-7, 0);
  const ReplayResult rl = luding::engine::replay_result(l.setup);
  const double dl = delta_star(l.setup.law);
  REQUIRE(rl.max_overlap > dl);
  CHECK(rl.residual_overlap == Approx((1.0 - 1.0 / 5.0) * dl).epsilon(1e-12));
}
