#pragma once
// The fixed benchmark set of docs/benchmarks.md, built in code (no file I/O, no io/ module):
// the regimes of cases/collide-*.json plus an orbit on the first line and a damped reload.
// 1 mm spheres of density 2000 kg/m³, k1 = 1000 N/m, kp/k1 = 5, φf = 0.05 unless named.
#include <string>
#include <vector>

#include "model/collision.hpp"
#include "model/params.hpp"

namespace luding::bench {

struct Case {
  std::string name;
  std::string description;
  model::LawParams law;
  model::Scene scene;
  bool head_on = true;  // false: GSL only (no exact solver, no Verlet)
};

// The 7 head-on cases and the oblique case, in that order.
std::vector<Case> standard_cases();

// Two equal spheres (radius r, density rho) or a sphere on a wall: m*, R*, a12, δc, γ_n, eq. (8)/(10),
// tangential masses for solid spheres (I = 2/5 m R²).
Case make_case(const std::string& name, const std::string& description, bool wall, double kp_ratio, double kc_ratio,
               double restitution, double v0, double cdf = 1.0, double f0 = 0.0);

}  // namespace luding::bench
