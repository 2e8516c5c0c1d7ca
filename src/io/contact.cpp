#include "contact.hpp"

#include <cmath>

#include "error.hpp"
#include "json_read.hpp"
#include "model/damping.hpp"
#include "model/stiffness.hpp"
#include "parameters.hpp"

namespace luding::io {

namespace {
using model::ParameterRow;
using model::row;

std::vector<std::string> contact_keys() {
  std::vector<std::string> k;
  for (const auto& p : contact_parameters()) {
    k.emplace_back(p.name);
    if (p.symbol_in_contact) k.emplace_back(p.symbol);
  }
  for (const char* s : {"tangential_damping", "viscous", "useCharacteristicVelocity"}) k.emplace_back(s);
  // LIGGGHTS tan_luding's ratio properties: read and checked by io/dem_oblique.cpp.
  for (const char* s : {"coeffFrictionStiffness", "FrictionViscosity"}) k.emplace_back(s);
  // LIGGGHTS rolling_friction luding's properties: read and checked by io/dem_oblique.cpp.
  for (const char* s : {"coeffRollingStiffness", "coefficientRollingViscousDamping"}) k.emplace_back(s);
  return k;
}

// One quantity by its manual name or, where the table allows, its symbol (never both), checked
// against the table's domain. A ratio row's symbol is absolute: its domain is scaled by k1.
std::optional<double> quantity(const json& c, const std::string& path, const ParameterRow& p, double k1 = NAN) {
  const bool by_name = c.contains(p.name), by_symbol = p.symbol_in_contact && c.contains(p.symbol);
  if (by_name && by_symbol)
    throw InputError(join_path(path, p.symbol), std::string("given twice (also as ") + join_path(path, p.name) + ")");
  if (by_name) {
    const double x = check_bound(join_path(path, p.name), bound_of(p.domain), *optional_number(c, p.name, path));
    return p.given == model::Given::ratio_to_k1 ? x * k1 : x;
  }
  if (!by_symbol) return std::nullopt;
  Bound b = bound_of(p.domain);
  if (p.given == model::Given::ratio_to_k1) b.lo *= k1, b.hi *= k1;  // kp > k1, kc <= 1e12 k1
  return check_bound(join_path(path, p.symbol), b, *optional_number(c, p.symbol, path));
}

// A law field: by name or symbol, else the table's default, else "missing".
double field_value(const json& c, const std::string& path, const ParameterRow& p, double k1 = NAN) {
  if (auto x = quantity(c, path, p, k1)) return *x;
  if (!std::isnan(p.fallback)) return p.given == model::Given::ratio_to_k1 ? p.fallback * k1 : p.fallback;
  throw InputError(join_path(path, p.name), std::string("missing (or give ") + p.symbol + ")");
}

double resolve_k1(const json& c, const std::string& path, const Geometry& g, json& echo) {
  const ParameterRow& k1_row = row("k1");
  const ParameterRow& v_row = row("V");
  const std::optional<double> k1 = quantity(c, path, k1_row);
  const auto v = quantity(c, path, v_row);
  const bool use_v = optional_switch(c, "useCharacteristicVelocity", path).value_or(false);
  if (v && (!k1 || use_v)) {
    // eq. (1) needs Y*, R*, m*.
    if (std::isnan(g.y_eff))
      throw InputError(join_path(path, v_row.name),
                       "k1 from eq. (1) needs youngsModulus and poissonsRatio on the bodies");
    if (std::isnan(g.pair.m_eff))
      throw InputError(join_path(path, v_row.name), "k1 from eq. (1) needs the body densities");
    echo["k1_source"] = std::string(v_row.name) + " (eq. 1)";
    return model::k1_from_characteristic_velocity(g.y_eff, g.pair.r_eff, g.pair.m_eff, *v);
  }
  if (!k1)
    throw InputError(join_path(path, k1_row.name),
                     std::string("missing (give ") + k1_row.name + ", k1, or " + v_row.name + " with youngsModulus)");
  echo["k1_source"] = c.contains("k1") ? "k1" : k1_row.name;
  return *k1;
}

void parse_viscous(const json& c, const std::string& path, model::Viscous& v) {
  v.on = optional_switch(c, "viscous", path).value_or(false);
  if (!v.on) return;
  auto need = [&](const ParameterRow& p) {
    auto x = quantity(c, path, p);
    if (!x) throw InputError(join_path(path, p.name), "missing (required with viscous on)");
    return *x;
  };
  v.fluid_viscosity = need(row("mu_f"));
  v.critical_stokes = need(row("St_c"));
  v.max_restitution = need(row("e_max"));
}
}  // namespace

namespace {
// μ, k_t/k1 and γ_t/γ_n (model::TangentialLaw): LIGGGHTS tan_luding's ratio properties
// (shared/spec dialects.md: kt = k1 coeffFrictionStiffness, γ_t = γ_n FrictionViscosity) where given,
// else k_t = k1 (2/7 k1 with conventions.tangential_stiffness two_sevenths) and γ_t = γ_n (0 with
// tangential_damping off). A ratio that contradicts its convention is refused, not overridden.
model::TangentialLaw tangential_law(const json& c, const std::string& path, double mu, bool two_sevenths, bool tdamp,
                                    json& echo) {
  model::TangentialLaw t;
  t.mu = mu;
  const ParameterRow &kt = row("kt_k1"), &gt = row("gt_gn");
  if (const auto x = quantity(c, path, kt)) {
    if (two_sevenths)
      throw InputError(join_path(path, kt.name),
                       "given together with conventions.tangential_stiffness two_sevenths: give one of them");
    t.kt_ratio = *x;
    echo[kt.name] = *x;
  } else if (two_sevenths) {
    t.kt_ratio = model::two_sevenths(1.0);
  }
  if (const auto x = quantity(c, path, gt)) {
    if (!tdamp) throw InputError(join_path(path, gt.name), "given together with tangential_damping off: give one of them");
    t.gt_ratio = *x;
    echo[gt.name] = *x;
  } else if (!tdamp) {
    t.gt_ratio = 0.0;
  }
  return t;
}
}  // namespace

json parse_contact(const json& c, const std::string& path, const Geometry& g, model::LawParams& law,
                   model::Tangential& tan, const model::Conventions& conv, bool two_sevenths) {
  expect_object(c, path);
  reject_unknown_keys(c, path, contact_keys());
  json echo;
  law.conv = conv;
  law.k1 = resolve_k1(c, path, g, echo);
  law.kp = field_value(c, path, row("kp"), law.k1);
  law.kc = field_value(c, path, row("kc"), law.k1);
  law.phi_f = field_value(c, path, row("phi_f"));
  law.f0 = field_value(c, path, row("f0"));
  law.a12 = 2.0 * g.pair.r_eff;
  const double cdf = quantity(c, path, row("cdf")).value_or(row("cdf").fallback);
  law.delta_c = (cdf - 1.0) * (g.wall ? g.r_i : g.r_i + g.r_j);  // eq. (8)
  parse_viscous(c, path, law.viscous);
  const ParameterRow &e_row = row("e"), &gamma_row = row("gamma_n");
  const auto e = quantity(c, path, e_row);
  const auto gamma = quantity(c, path, gamma_row);
  if (e && gamma)
    throw InputError(join_path(path, gamma_row.name), std::string("given twice (also as ") + e_row.name + ")");
  if (e && std::isnan(g.pair.m_eff) && *e < 1.0)
    throw InputError(join_path(path, e_row.name), "damping from eq. (10) needs the body densities");
  law.gamma_n = gamma ? *gamma : (e && *e < 1.0 ? model::gamma_from_restitution(*e, g.pair.m_eff, law.k1) : 0.0);
  tan.mu = quantity(c, path, row("mu")).value_or(row("mu").fallback);
  quantity(c, path, row("mu_r"));  // its domain; where it acts (dem.rolling_friction): io/dem_oblique.cpp
  const bool tdamp = optional_switch(c, "tangential_damping", path).value_or(true);
  law.tangential = tangential_law(c, path, tan.mu, two_sevenths, tdamp, echo);
  tan.k_t = law.tangential.kt_ratio * law.k1;  // eq. (12): k1, or (2/7) k1 = model::two_sevenths(k1) exactly
  tan.gamma_t = law.tangential.gt_ratio * law.gamma_n;
  echo.update(json{{"k1", law.k1},
                   {"kp", law.kp},
                   {"kc", law.kc},
                   {"phi_f", law.phi_f},
                   {"f0", law.f0},
                   {"gamma_n", law.gamma_n},
                   {row("cdf").name, cdf},
                   {"delta_c", law.delta_c},
                   {"delta_star", model::delta_star(law)},
                   {"viscous", law.viscous.on ? "on" : "off"},
                   {"tangential_damping", tdamp ? "on" : "off"},
                   {row("mu").name, tan.mu}});
  if (law.viscous.on)
    echo.update(json{{row("mu_f").name, law.viscous.fluid_viscosity},
                     {row("St_c").name, law.viscous.critical_stokes},
                     {row("e_max").name, law.viscous.max_restitution}});
  return echo;
}

}  // namespace luding::io
