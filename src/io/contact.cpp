#include "contact.hpp"

#include <cmath>

#include "error.hpp"
#include "json_read.hpp"
#include "model/damping.hpp"
#include "model/stiffness.hpp"
#include "parameters.hpp"

namespace luding::io {

namespace {
std::vector<std::string> contact_keys() {
  std::vector<std::string> k;
  for (const auto& p : contact_parameters()) {
    k.emplace_back(p.name);
    if (*p.symbol) k.emplace_back(p.symbol);
  }
  for (const char* s : {"tangential_damping", "viscous", "useCharacteristicVelocity"}) k.emplace_back(s);
  return k;
}

// One quantity, by its manual name or its symbol (never both); checked against the table.
std::optional<double> quantity(const json& c, const std::string& path, const char* name) {
  const ParamSpec& spec = parameter(name);
  const bool by_name = c.contains(spec.name), by_symbol = *spec.symbol && c.contains(spec.symbol);
  if (by_name && by_symbol)
    throw InputError(join_path(path, spec.symbol),
                     std::string("given twice (also as ") + join_path(path, spec.name) + ")");
  if (by_name) return check_bound(join_path(path, spec.name), spec.bound, *optional_number(c, spec.name, path));
  return std::nullopt;
}

double resolve_k1(const json& c, const std::string& path, const Geometry& g, json& echo) {
  const auto by_value = quantity(c, path, "elasticStiffness");
  std::optional<double> k1 = by_value;
  if (!k1 && c.contains("k1"))
    k1 = check_bound(join_path(path, "k1"), parameter("k1").bound, *optional_number(c, "k1", path));
  const auto v = quantity(c, path, "characteristicVelocity");
  const bool use_v = optional_switch(c, "useCharacteristicVelocity", path).value_or(false);
  if (v && (!k1 || use_v)) {
    // eq. (1) needs Y*, R*, m*.
    if (std::isnan(g.y_eff))
      throw InputError(join_path(path, "characteristicVelocity"),
                       "k1 from eq. (1) needs youngsModulus and poissonsRatio on the bodies");
    if (std::isnan(g.pair.m_eff))
      throw InputError(join_path(path, "characteristicVelocity"), "k1 from eq. (1) needs the body densities");
    echo["k1_source"] = "characteristicVelocity (eq. 1)";
    return model::k1_from_characteristic_velocity(g.y_eff, g.pair.r_eff, g.pair.m_eff, *v);
  }
  if (!k1)
    throw InputError(join_path(path, "elasticStiffness"),
                     "missing (give elasticStiffness, k1, or characteristicVelocity with youngsModulus)");
  echo["k1_source"] = c.contains("k1") ? "k1" : "elasticStiffness";
  return *k1;
}

// A stiffness given as a ratio to k1 (manual name) or absolute (symbol).
double ratio_or_absolute(const json& c, const std::string& path, const char* name, double k1,
                         std::optional<double> fallback_ratio) {
  const ParamSpec& spec = parameter(name);
  if (auto r = quantity(c, path, name)) return *r * k1;
  if (c.contains(spec.symbol)) {
    const double x = *optional_number(c, spec.symbol, path);
    if (std::string(spec.symbol) == "kp")
      return check_bound(join_path(path, "kp"), {k1, 1e12 * k1, true, false}, x);  // kp > k1
    return check_bound(join_path(path, spec.symbol), {0, 1e12 * k1, false, false}, x);
  }
  if (fallback_ratio) return *fallback_ratio * k1;
  throw InputError(join_path(path, spec.name), std::string("missing (or give ") + spec.symbol + ")");
}

void parse_viscous(const json& c, const std::string& path, model::Viscous& v) {
  v.on = optional_switch(c, "viscous", path).value_or(false);
  if (!v.on) return;
  auto need = [&](const char* k) {
    auto x = quantity(c, path, k);
    if (!x) throw InputError(join_path(path, k), "missing (required with viscous on)");
    return *x;
  };
  v.fluid_viscosity = need("FluidViscosity");
  v.critical_stokes = need("CriticalStokes");
  v.max_restitution = need("MaximumRestitution");
}
}  // namespace

json parse_contact(const json& c, const std::string& path, const Geometry& g, model::LawParams& law,
                   model::Tangential& tan, const model::Conventions& conv, bool two_sevenths) {
  expect_object(c, path);
  reject_unknown_keys(c, path, contact_keys());
  json echo;
  law.conv = conv;
  law.k1 = resolve_k1(c, path, g, echo);
  law.kp = ratio_or_absolute(c, path, "coefficientMaxElasticStiffness", law.k1, std::nullopt);
  law.kc = ratio_or_absolute(c, path, "coefficientAdhesionStiffness", law.k1, 0.0);
  if (auto phi = quantity(c, path, "coefficientPlasticityDepth")) law.phi_f = *phi;
  else if (c.contains("phi_f"))
    law.phi_f = check_bound(join_path(path, "phi_f"), parameter("phi_f").bound, *optional_number(c, "phi_f", path));
  else throw InputError(join_path(path, "coefficientPlasticityDepth"), "missing (or give phi_f)");
  law.f0 = quantity(c, path, "pullOffForce").value_or(0.0);
  if (c.contains("f0")) law.f0 = check_bound(join_path(path, "f0"), parameter("f0").bound, *optional_number(c, "f0", path));
  law.a12 = 2.0 * g.pair.r_eff;
  const double cdf = quantity(c, path, "contact_distance_factor").value_or(1.01);
  law.delta_c = (cdf - 1.0) * (g.wall ? g.r_i : g.r_i + g.r_j);  // eq. (8)
  parse_viscous(c, path, law.viscous);
  const auto e = quantity(c, path, "coefficientRestitution");
  const auto gamma = quantity(c, path, "gamma_n");
  if (e && gamma) throw InputError(join_path(path, "gamma_n"), "given twice (also as coefficientRestitution)");
  if (e && std::isnan(g.pair.m_eff) && *e < 1.0)
    throw InputError(join_path(path, "coefficientRestitution"), "damping from eq. (10) needs the body densities");
  law.gamma_n = gamma ? *gamma : (e && *e < 1.0 ? model::gamma_from_restitution(*e, g.pair.m_eff, law.k1) : 0.0);
  tan.mu = quantity(c, path, "coefficientFriction").value_or(0.0);
  if (const auto mr = quantity(c, path, "coefficientRollingFriction"); mr && *mr != 0.0)  // issue 10 item 8
    throw InputError(join_path(path, "coefficientRollingFriction"),
                     "rolling resistance is not implemented (head-on and oblique impacts have no rolling model); "
                     "only 0 is accepted, got " + show(c.at("coefficientRollingFriction")));
  tan.k_t = two_sevenths ? 2.0 / 7.0 * law.k1 : law.k1;                      // eq. (12)
  const bool tdamp = optional_switch(c, "tangential_damping", path).value_or(true);
  tan.gamma_t = tdamp ? law.gamma_n : 0.0;
  echo.update(json{{"k1", law.k1}, {"kp", law.kp}, {"kc", law.kc}, {"phi_f", law.phi_f}, {"f0", law.f0},
                   {"gamma_n", law.gamma_n}, {"contact_distance_factor", cdf}, {"delta_c", law.delta_c},
                   {"delta_star", model::delta_star(law)}, {"viscous", law.viscous.on ? "on" : "off"},
                   {"tangential_damping", tdamp ? "on" : "off"}, {"coefficientFriction", tan.mu}});
  if (law.viscous.on)
    echo.update(json{{"FluidViscosity", law.viscous.fluid_viscosity}, {"CriticalStokes", law.viscous.critical_stokes},
                     {"MaximumRestitution", law.viscous.max_restitution}});
  return echo;
}

}  // namespace luding::io
