#pragma once
// Shared scenes of the tests (and of tools/bench/micro.cpp): the model.md §5 parameter table (k1 = 100, kp/k1 = 5,
// kc = 100, φf = 0.05, a12 = 0.5: with m* = 1, ω1 = 10, δ* = 0.03125, v* = 0.3125,
// v_s1 = 0.15625, v_r2 = 0.3608) and a head-on scene at approach speed v0.
#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::testing {

inline model::LawParams table(double kc = 100) {
  model::LawParams p;
  p.k1 = 100;
  p.kp = 500;
  p.kc = kc;
  p.phi_f = 0.05;
  p.a12 = 0.5;
  return p;
}

inline model::Scene scene(double v0, double m = 1.0) {
  model::Scene s;
  s.pair = {m, 0.25};
  s.approach_speed = v0;
  return s;
}

}  // namespace luding::testing
