#pragma once
// Shared scenes of the tests (and of tools/bench/micro.cpp): the model.md §5 parameter table (k1 = 100, kp/k1 = 5,
// kc = 100, φf = 0.05, a12 = 0.5: with m* = 1, ω1 = 10, δ* = 0.03125, v* = 0.3125,
// v_s1 = 0.15625, v_r2 = 0.3608) and a head-on scene at approach speed v0; the sticking law and pair of
// cases/sweep-sticking.json and log-spaced velocities (the sweep tests).
#include <cmath>
#include <cstddef>
#include <vector>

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

// cases/sweep-sticking.json: kc/k1 = 2, two 1 mm spheres of 2000 kg/m³ (m* = 4.18879e-6 kg,
// R* = 0.5 mm); a sticking window opens inside 1 mm/s … 10 m/s.
inline model::LawParams sticking_law() {
  model::LawParams p;
  p.k1 = 1000;
  p.kp = 5000;
  p.kc = 2000;
  p.phi_f = 0.05;
  p.a12 = 1e-3;
  return p;
}
inline model::Pair sticking_pair() { return {4.18879020478639e-6, 5e-4}; }

// n velocities from a to b, evenly spaced in log v (the sweep's "spacing": "log").
inline std::vector<double> log_range(double a, double b, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = a * std::pow(b / a, double(i) / double(n - 1));
  return v;
}

}  // namespace luding::testing
