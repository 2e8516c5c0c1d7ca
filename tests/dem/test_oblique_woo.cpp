// Woo's oblique replay (dem/tangential_woo.hpp): no Woo binary runs here, so the tests are the
// properties of its rules derived by hand from Luding.cpp and L6Geom.cpp (docs/dialects.md).
// Against a wall the normal is fixed (Cg2_Wall_Sphere_L6Geom), so the impulses are exact sums:
// every step's normal force fn acts along n, and after the creation step (whose L6Geom.vel is
// zero: no tangential force, no rolling torque) a contact that slides throughout has
// |F_t| = tanφ fn (sliding routine, dynDivStat = 1) and a rolling torque statR fn a12 (kc = 0).
#include <catch2/catch.hpp>

#include "engine/replay.hpp"
#include "dem/tangential_woo.hpp"
#include "engine/replay_oblique_leapfrog.hpp"
#include "scenes.hpp"

using namespace luding;
using namespace luding::dem;
using luding::model::dot;

namespace {
LeapfrogSetup woo(double angle, bool wall, double gamma_scale = 1.0) {
  const Scene s = make_scene("woo", Code::woo, 1e4, 5, 0.0, 0.05, 0, 0.8, 1.0, 6.4e-7, 0, false, wall);
  LeapfrogSetup o;
  o.s = s.setup;
  o.s.law.gamma_n *= gamma_scale;
  o.angle_deg = angle;
  o.inertia1 = o.inertia2 = 0.4 * o.s.m1 * o.s.r1 * o.s.r1;
  return o;
}
}  // namespace

TEST_CASE("woo oblique: undamped at 0 deg the oblique replay is the head-on replay", "[dem][oblique]") {
  // Undamped only: the oblique replay gives the creation step no dashpot (L6Geom.vel = 0 on
  // creation), the head-on replay's Woo routine sees the approach speed there.
  for (bool wall : {false, true}) {
    LeapfrogSetup o = woo(0.0, wall, 0.0);
    o.tan_phi = 0.5;
    o.k_t = 2.0 / 7.0 * o.s.law.k1;
    const model::CollisionResult a = engine::replay_oblique_leapfrog(o), h = engine::replay(o.s);
    INFO((wall ? "wall" : "pair"));
    CHECK(a.restitution == Approx(h.restitution).epsilon(1e-12));
    CHECK(a.max_overlap == Approx(h.max_overlap).epsilon(1e-12));
  }
}

TEST_CASE("woo oblique: a sphere sliding on a wall loses tan(phi) of the normal impulse", "[dem][oblique]") {
  LeapfrogSetup o = woo(60.0, true);
  o.tan_phi = 0.1;
  o.k_t = 0.0;                        // kt = 0: ξ stays 0, the trial force is −viscT v
  o.visc_t = 1e3 * o.s.law.gamma_n;  // far beyond the limit while the contact point slips
  const Planar in = engine::oblique_steps(o, 0);
  const model::CollisionResult r = engine::replay_oblique_leapfrog(o);
  const Planar out = engine::oblique_steps(o, r.solver.steps);
  const double jn = o.s.m1 * (in.v1.x - out.v1.x);                              // Σ fn dt
  const double first = o.s.law.k1 * o.s.v0 * o.s.dt * o.s.dt;                   // creation step: k1 (v0 dt) dt
  CHECK(o.s.m1 * (in.v1.z - out.v1.z) == Approx(o.tan_phi * (jn - first)).epsilon(1e-12));
  // The torque is the same force on the lever cp − x1 (= r − δ along n: no torque from F_n).
  CHECK(out.w1 > 0.0);
  // Still slipping forward at separation: e_t = −u_out/u_in in (−1, 0), near the sliding
  // closed form −1 + (1 + m R²/I) μ (1 + e_n) cot θ (issue 22), which takes the lever R where
  // Woo's is r − δ (cp − x1) and lets the creation step slide too: within max δ/R.
  const double closed = -1.0 + 3.5 * o.tan_phi * (1.0 + r.restitution) / std::tan(M_PI / 3.0);
  INFO("e_n " << r.restitution << " e_t " << r.restitution_tangential << " closed form " << closed
              << " max overlap/R " << r.max_overlap / o.s.r1);
  CHECK(r.restitution_tangential < 0.0);
  CHECK(std::fabs(r.restitution_tangential - closed) < (1.0 + closed) * r.max_overlap / o.s.r1);
  CHECK(r.normal_turn_deg == 0.0);
}

TEST_CASE("woo oblique: rolling resistance (kr = 0, viscous trial) brakes the spin by statR fn a12", "[dem][oblique]") {
  LeapfrogSetup o = woo(0.0, true);
  o.spin1 = 200.0;  // rad/s: R ω = 0.2 m/s at the contact point
  o.stat_r = 0.05;
  o.visc_r = 1e3;  // N m s: the trial torque is far beyond statR fn a12
  const Planar in = engine::oblique_steps(o, 0);
  const model::CollisionResult r = engine::replay_oblique_leapfrog(o);
  const Planar out = engine::oblique_steps(o, r.solver.steps);
  const double jn = o.s.m1 * (in.v1.x - out.v1.x), first = o.s.law.k1 * o.s.v0 * o.s.dt * o.s.dt;
  CHECK(o.inertia1 * (in.w1 - out.w1) == Approx(o.stat_r * o.s.law.a12 * (jn - first)).epsilon(1e-12));
  CHECK(out.v1.z == 0.0);                  // tan φ = 0 and head-on: nothing acts tangentially
  CHECK(r.spin_out_i == Approx(out.w1).epsilon(1e-15));
  // The rolling spring alone (viscR = 0, statR large): an elastic torque −kr ξ, never sliding,
  // gives the spin back reversed in part and takes no energy from the normal motion.
  LeapfrogSetup e = o;
  e.visc_r = 0.0;
  e.stat_r = 1e3;
  e.k_r = 1e-6;
  const model::CollisionResult re = engine::replay_oblique_leapfrog(e);
  CHECK(re.restitution == Approx(engine::replay_oblique_leapfrog(woo(0.0, true)).restitution).epsilon(1e-14));
  CHECK(re.spin_out_i < o.spin1);
}

TEST_CASE("woo oblique: the local frame carried to first order stays orthonormal to the normal", "[dem][oblique]") {
  // Woo's ContactLoop runs after the drift, so an oblique pair meets with n_z ≠ 0 and
  // setInitialLocalCoords puts trsf's y axis in the plane: each step it is turned by n⁻ × n
  // through the mid-step column (L6Geom.cpp:110,116, a midpoint rule: O(dθ³) a step) and
  // re-orthonormalised every 100 steps. Driven here by hand (leapfrog: kick with the last load,
  // drift, contact), with dθ ≈ 5e-4 rad a step over ~460 steps the tangent must stay a unit
  // vector normal to n within 460 dθ³ ≈ 6e-8; a frame turned the wrong way would leave n by
  // 2 dθ = 1e-3 in one step.
  const Scene s = make_scene("woo", Code::woo, 1e3, 5, 0.2, 0.05, 0, 0.8, 1.0, 6.4e-7, 0);
  LeapfrogSetup o;
  o.s = s.setup;
  o.angle_deg = 60.0;
  o.inertia1 = o.inertia2 = 0.4 * o.s.m1 * o.s.r1 * o.s.r1;
  o.tan_phi = 0.3;
  o.k_t = 2.0 / 7.0 * o.s.law.k1;
  Planar p = engine::oblique_steps(o, 0);
  WooContact c(o, false);
  PairLoad load;
  double worst_dot = 0.0, worst_len = 0.0, turn = 0.0;
  long on = 0;
  for (long k = 0; k < 100000 && (on == 0 || c.active()); ++k) {
    p.v1 = p.v1 + o.s.dt * Vec2{load.f1.x / o.s.m1, load.f1.z / o.s.m1};
    p.v2 = p.v2 + o.s.dt * Vec2{-load.f1.x / o.s.m2, -load.f1.z / o.s.m2};
    p.w1 += o.s.dt * load.t1 / o.inertia1;
    p.w2 += o.s.dt * load.t2 / o.inertia2;
    p.x1 = p.x1 + o.s.dt * p.v1;
    p.x2 = p.x2 + o.s.dt * p.v2;
    load = c.evaluate(p, k);
    if (!c.active()) continue;
    ++on;
    if (on == 1) CHECK(c.in_plane_y());  // the in-plane case from the first contact on
    worst_dot = std::fmax(worst_dot, std::fabs(dot(c.tangent(), c.normal())));
    worst_len = std::fmax(worst_len, std::fabs(std::sqrt(dot(c.tangent(), c.tangent())) - 1.0));
    turn = std::fabs(model::turn_deg(c.first_normal(), c.normal()));
  }
  INFO("steps in contact " << on << ", turn " << turn << " deg, |t.n| " << worst_dot << ", ||t| - 1| " << worst_len);
  CHECK(on > 100);
  CHECK(turn > 1.0);
  CHECK(worst_dot < 1e-7);
  CHECK(worst_len < 1e-7);
}

TEST_CASE("oblique replays: the work tally closes the energy balance", "[dem][oblique]") {
  // impact = rebound + plastic + viscous + friction to round-off (engine/replay_oblique_leapfrog.hpp);
  // μ = 0 against a wall leaves no tangential work; a sliding contact's friction work is > 0.
  for (Code code : {Code::yade, Code::woo}) {
    for (bool wall : {false, true}) {
      for (double mu : {0.0, 0.4}) {
        const Scene s = make_scene("e", code, 1e3, 5, 0.2, 0.05, 0, 0.8, 1.0, 2e-6, 0, false, wall);
        LeapfrogSetup o;
        o.s = s.setup;
        o.angle_deg = 50.0;
        o.inertia1 = o.inertia2 = 0.4 * o.s.m1 * o.s.r1 * o.s.r1;
        o.tan_phi = mu;
        o.k_t = 2.0 / 7.0 * o.s.law.k1;
        o.visc_t = o.s.law.gamma_n;
        const model::CollisionResult r = engine::replay_oblique_leapfrog(o);
        const model::Energy& e = r.energy;
        INFO(code_name(code) << (wall ? " wall" : " pair") << " mu " << mu << ": impact " << e.impact << " rebound "
                             << e.rebound << " plastic " << e.plastic << " viscous " << e.viscous << " friction "
                             << e.friction);
        REQUIRE_FALSE(r.stuck);
        CHECK(std::fabs(e.impact - e.rebound - e.plastic - e.viscous - e.friction) <= 1e-12 * e.impact);
        // A Yade wall contact is an elastic kp spring (δ* = 0): its "plastic" work is only the
        // scheme's O((ω dt)²) error of the spring's discrete work (ω dt ≈ 0.04 here).
        if (code == Code::yade && wall)
          CHECK(std::fabs(e.plastic) <= 1e-2 * e.impact);
        else
          CHECK(e.plastic > 0.0);
        CHECK(e.viscous > 0.0);
        if (mu == 0.0 && wall) CHECK(std::fabs(e.friction) <= 1e-14 * e.impact);
        if (mu > 0.0) CHECK(e.friction > 0.0);
      }
    }
  }
}
