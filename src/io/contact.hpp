#pragma once
// contact{} of CASE.json → LawParams (docs/model.md §2): k1 given or from eq. (1), ratios or
// absolute symbols, damping γ_n given or from e (eq. 10), viscous settings (rows of the table).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "case.hpp"

namespace luding::io {

struct Geometry {
  double r_i = NAN, r_j = NAN;  // r_j infinite for a wall
  bool wall = false;
  model::Pair pair;    // m_eff NaN when densities are not given
  double y_eff = NAN;  // NaN when no modulus is given
};
Geometry parse_bodies(const nlohmann::json& bodies, const std::string& path, bool need_mass, std::vector<Body>& out);

// Resolves `contact` into law (conventions already set); returns the resolved echo.
nlohmann::json parse_contact(const nlohmann::json& contact, const std::string& path, const Geometry& g,
                             model::LawParams& law, model::Tangential& tan, const model::Conventions& conv,
                             bool tangential_two_sevenths);

}  // namespace luding::io
