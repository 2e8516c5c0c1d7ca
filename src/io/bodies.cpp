#include <cmath>

#include "contact.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "model/stiffness.hpp"
#include "parameters.hpp"

namespace luding::io {

double Body::mass() const { return wall ? INFINITY : density * 4.0 / 3.0 * M_PI * std::pow(radius, 3); }

namespace {
constexpr double kMinYoungsSI = 5e6;  // manual: Y >= 5e6 Pa in SI (LIGGGHTS refuses below)

Body parse_body(const json& b, const std::string& path, bool need_mass) {
  expect_object(b, path);
  reject_unknown_keys(b, path, {"radius", "density", "youngsModulus", "poissonsRatio", "wall"});
  Body body;
  if (b.contains("wall")) {
    if (!b.at("wall").is_boolean())
      throw InputError(join_path(path, "wall"), "must be true or false, got " + show(b.at("wall")));
    body.wall = b.at("wall").get<bool>();
  }
  if (body.wall) {
    for (const char* k : {"radius", "density"})
      if (b.contains(k)) throw InputError(join_path(path, k), "a wall has no " + std::string(k));
  } else {
    const auto r = optional_number(b, "radius", path);
    if (!r) throw InputError(join_path(path, "radius"), "missing (every sphere needs a radius)");
    body.radius = check_bound(join_path(path, "radius"), Bound::closed(1e-12, 1e6), *r);
    if (auto d = optional_number(b, "density", path))
      body.density = check_bound(join_path(path, "density"), Bound::closed(1e-6, 1e8), *d);
    else if (need_mass)
      throw InputError(join_path(path, "density"), "missing (this command needs the masses)");
  }
  if (auto y = optional_number(b, "youngsModulus", path))
    body.youngs = check_bound(join_path(path, "youngsModulus"), Bound::closed(kMinYoungsSI, 1e15), *y);
  if (auto nu = optional_number(b, "poissonsRatio", path))
    body.poisson = check_bound(join_path(path, "poissonsRatio"), Bound::open(-1.0, 0.5), *nu);
  if (std::isnan(body.youngs) != std::isnan(body.poisson))
    throw InputError(join_path(path, std::isnan(body.youngs) ? "youngsModulus" : "poissonsRatio"),
                     "missing (youngsModulus and poissonsRatio go together)");
  return body;
}
}  // namespace

Geometry parse_bodies(const json& bodies, const std::string& path, bool need_mass, std::vector<Body>& out) {
  if (!bodies.is_array() || bodies.size() != 2)
    throw InputError(path, "must be an array of two bodies, got " + show(bodies));
  out = {parse_body(bodies[0], join_path(path, 0), need_mass), parse_body(bodies[1], join_path(path, 1), need_mass)};
  if (out[0].wall) throw InputError(join_path(path, 0), "the first body must be a sphere (a wall may be the second)");
  Geometry g;
  g.wall = out[1].wall;
  g.r_i = out[0].radius;
  g.r_j = g.wall ? INFINITY : out[1].radius;
  g.pair.r_eff = g.wall ? g.r_i : g.r_i * g.r_j / (g.r_i + g.r_j);  // §1: R*, wall R* = R_i
  const double mi = out[0].mass(), mj = out[1].mass();
  g.pair.m_eff = g.wall ? mi : mi * mj / (mi + mj);  // §1: m*, wall m* = m_i
  const bool yi = !std::isnan(out[0].youngs), yj = !std::isnan(out[1].youngs);
  if (yi && (yj || g.wall)) {
    const double cj = yj ? model::compliance(out[1].youngs, out[1].poisson) : 0.0;  // rigid wall
    g.y_eff = model::effective_modulus(model::compliance(out[0].youngs, out[0].poisson), cj);
  }
  return g;
}

}  // namespace luding::io
