// The oblique outcome in a frame (model/oblique.hpp): the contract's definitions
// e_n = −(g_out·n0)/(g_in·n0), e_t = −(u_out·t0)/(u_in·t0), u = g + (R_i ω_i + R_j ω_j) × n0.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/oblique.hpp"

using namespace luding::model;
using Catch::Matchers::WithinAbs;

TEST_CASE("spin cross product: a ball spinning +y moves its lowest point along +x", "[oblique]") {
  // Contact point below the centre (n = −ẑ from the ball to the wall): ŷ × (−ẑ) = −x̂, so a +y
  // spin moves the lowest point towards −x: a ball rolling towards +x spins about +y (ω = ẑ × v/R).
  const Vec2 u = spin_cross(2.0, {0.0, -1.0});
  CHECK(u.x == -2.0);
  CHECK(u.z == 0.0);
  CHECK(dot(tangent_of({0.0, -1.0}), Vec2{1.0, 0.0}) == -1.0);
}

TEST_CASE("frame outcome of a ball that reflects specularly and of one that ends rolling", "[oblique]") {
  const Vec2 n{0.0, -1.0};  // ball above a wall, normal from the ball to the wall
  const RelativeMotion in{{3.0, -4.0}, 0.0};
  // Specular, e_n = 0.5: the normal component halves and flips, the tangential one is kept.
  const FrameOutcome spec = frame_outcome(in, {{3.0, 2.0}, 0.0}, n);
  CHECK_THAT(spec.restitution, WithinAbs(0.5, 1e-15));
  CHECK_THAT(spec.restitution_tangential, WithinAbs(-1.0, 1e-15));
  CHECK_THAT(spec.rebound_angle_deg, WithinAbs(std::atan2(3.0, 2.0) * 180.0 / M_PI, 1e-12));
  // Rolling without slip after the impact: the contact point is at rest, e_t = 0, whatever the
  // centre's speed; rolling to +x spins +y (R ω = v_x for this n).
  const FrameOutcome roll = frame_outcome(in, {{2.0, 1.0}, 2.0}, n);
  CHECK_THAT(roll.restitution_tangential, WithinAbs(0.0, 1e-15));
  CHECK_THAT(roll.restitution, WithinAbs(0.25, 1e-15));
}

TEST_CASE("the tangent is oriented by the incoming contact-point velocity", "[oblique]") {
  const Vec2 n{1.0, 0.0};
  const RelativeMotion in{{1.0, -0.5}, 0.0}, out{{-0.5, 0.25}, 0.0};
  const FrameOutcome f = frame_outcome(in, out, n);
  CHECK_THAT(f.restitution, WithinAbs(0.5, 1e-15));
  CHECK_THAT(f.restitution_tangential, WithinAbs(0.5, 1e-15));  // u_t reversed to half
  CHECK(f.rebound_angle_deg < 0.0);                               // moving backwards along t
  // The turn is positive towards tangent_of(n0) = ŷ × n0 = −ẑ here.
  CHECK_THAT(turn_deg(n, {0.0, -1.0}), WithinAbs(90.0, 1e-12));
  CHECK_THAT(turn_deg(n, {std::cos(0.1), std::sin(0.1)}), WithinAbs(-0.1 * 180.0 / M_PI, 1e-12));
}
