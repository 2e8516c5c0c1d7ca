// The oblique part of a `dem` case (docs/dialects.md "Oblique replays"): dem.tangential and the
// LIGGGHTS tan_luding ratio properties under their LIGGGHTS names in `contact`. A key a code or a
// tangential model does not read is refused with the reason, never ignored.
#include <string>

#include "dem.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "number_format.hpp"
#include "parameters.hpp"
#include "text.hpp"

namespace luding::io {

namespace {
bool liggghts(dem::Code c) { return c == dem::Code::liggghts_luding || c == dem::Code::liggghts_hysteresis; }

// A ratio property of tan_luding: > 0 (LIGGGHTS global_properties.cpp: "coeffMu > 0 required",
// "coeffFricVisc > 0 required"), default 1 (the history model's value).
double ratio(const json& contact, const std::string& path, const char* key) {
  if (!contact.contains(key)) return 1.0;
  return check_bound(join_path(path, key), Bound::open(0.0, 1e6), *optional_number(contact, key, path));
}
// Woo's rolling spring and viscosity: dem.krDivKn (≥ 0) and dem.viscR (≥ 0, N m s), only for
// dem.code woo. With μ_r = statR > 0 and a key not given, Woo's LudingMat default
// (Luding.hpp:16 krDivKn = 0.2, :18 viscR = 0.1); with μ_r = 0 they stay 0 unless given (the
// torque is zero then, Luding.cpp:215).
void resolve_woo_rolling(dem::ObliqueLaw& o, const json& dem, const std::string& dp, bool woo) {
  for (const char* k : {"krDivKn", "viscR"})
    if (dem.is_object() && dem.contains(k) && !woo)
      throw InputError(join_path(dp, k), std::string("Woo's LudingMat rolling property, only for dem.code woo; got ") +
                                             show(dem.at(k)));
  if (!woo) return;
  const bool on = o.mu_r != 0.0;
  o.woo_rolling = on;
  auto get = [&](const char* k, double woo_default) {
    if (!dem.is_object() || !dem.contains(k)) return on ? woo_default : 0.0;
    return check_bound(join_path(dp, k), Bound::closed(0.0, 1e12), *optional_number(dem, k, dp));
  };
  o.kr_div_kn = get("krDivKn", 0.2);
  o.visc_r = get("viscR", 0.1);
}

// coeffRollingStiffness and coefficientRollingViscousDamping (global_properties.cpp:73,102): the
// first read by rolling_model_luding.h:80-82, the second by it and rolling_model_epsd.h:89-92
// (LIGGGHTS stops without them); refused everywhere else.
void resolve_rolling_spring(Case& c, const json& contact, const std::string& path) {
  const std::string cp = join_path(path, "contact");
  const dem::RollingModel m = c.dem.on ? c.dem.oblique.rolling : dem::RollingModel::none;
  const char* keys[] = {"coeffRollingStiffness", "coefficientRollingViscousDamping"};
  const bool reads[] = {m == dem::RollingModel::luding, m == dem::RollingModel::luding || m == dem::RollingModel::epsd};
  const char* who[] = {"luding", "luding or epsd"};
  double* slots[] = {&c.dem.oblique.roll_stiffness, &c.dem.oblique.roll_visc};
  for (int k = 0; k < 2; ++k) {
    const bool given = contact.is_object() && contact.contains(keys[k]);
    if (given && !reads[k])
      throw InputError(join_path(cp, keys[k]), std::string("a property of LIGGGHTS rolling_friction ") + who[k] +
                                                   ", read only with dem.code liggghts-luding and dem.rolling_friction " +
                                                   who[k] + "; got " + show(contact.at(keys[k])));
    if (!reads[k]) continue;
    if (!given)
      throw InputError(join_path(cp, keys[k]), std::string("required by dem.rolling_friction ") + who[k] + "; missing");
    *slots[k] = check_bound(join_path(cp, keys[k]), Bound::closed(0.0, 1e6), *optional_number(contact, keys[k], cp));
  }
}

// dem.rolling_friction (LIGGGHTS pair_style keyword) and contact.coefficientRollingFriction: μ_r
// acts only in a replay of a LIGGGHTS code with epsd2 or cdt, or of Woo (statR = μ_r);
// everywhere else a μ_r ≠ 0 is refused with the reason.
void resolve_rolling(Case& c, const json& contact, const json& dem, const std::string& path) {
  const char* mu_key = "coefficientRollingFriction";
  const double mu_r = contact.is_object() && contact.contains(mu_key) ? *optional_number(contact, mu_key, path) : 0.0;
  dem::ObliqueLaw& o = c.dem.oblique;
  if (c.dem.on && dem.is_object() && dem.contains("rolling_friction")) {
    const std::string key = join_path(path, "dem.rolling_friction");
    if (!liggghts(c.dem.code))
      throw InputError(key, std::string("only for liggghts-luding and liggghts-hysteresis; ") +
                                dem::code_name(c.dem.code) + " is not replayed with rolling friction (" +
                                (c.dem.code == dem::Code::mercurydpm
                                     ? "its exported SlidingFrictionSpecies has none"
                                     : "its rolling model is not public or not replayed") +
                                ", docs/dialects.md)");
    const json& v = dem.at("rolling_friction");
    if (v == "epsd3")  // rolling_model_epsd3.h
      throw InputError(key, "\"" + v.get<std::string>() +
                                "\" is a LIGGGHTS 3.8.0 rolling model that ludingcal does not replay (epsd2, cdt, luding, epsd)");
    const std::string m =
        *optional_choice(dem, "rolling_friction", join_path(path, "dem"), {"off", "epsd2", "cdt", "luding", "epsd"});
    o.rolling = m == "epsd2"    ? dem::RollingModel::epsd2
                : m == "cdt"    ? dem::RollingModel::cdt
                : m == "luding" ? dem::RollingModel::luding
                : m == "epsd"   ? dem::RollingModel::epsd
                                : dem::RollingModel::none;
    // rolling_model_luding.h:70-71 reads kc/f0 from slots only model luding registers; epsd's
    // kr takes sidata.kn (rolling_model_epsd.h:282), = k1 only in model luding (:195).
    if ((o.rolling == dem::RollingModel::luding || o.rolling == dem::RollingModel::epsd) &&
        c.dem.code != dem::Code::liggghts_luding)
      throw InputError(key, m + " needs LIGGGHTS model luding (" +
                                (m == "luding" ? "its kc/f0 history slots" : "kr from sidata.kn = k1, not replayed for hooke/hysteresis") +
                                "); got " + std::string(dem::code_name(c.dem.code)));
  }
  resolve_rolling_spring(c, contact, path);
  o.mu_r = mu_r;
  const bool woo = c.dem.on && c.dem.code == dem::Code::woo;
  resolve_woo_rolling(o, dem, join_path(path, "dem"), woo);
  if (mu_r != 0.0 && o.rolling == dem::RollingModel::none && !woo)
    throw InputError(join_path(join_path(path, "contact"), mu_key),
                     "acts only in a dem replay of liggghts-luding / liggghts-hysteresis with dem.rolling_friction "
                     "epsd2, cdt, luding or epsd, or of woo (its statR; no continuum engine has a rolling model); got " +
                         show(contact.at(mu_key)));
}
}  // namespace

void resolve_oblique_dem(Case& c, const json& contact, const json& dem, const json& conventions,
                         const std::string& path) {
  const std::string cp = join_path(path, "contact");
  const bool on = c.dem.on;
  dem::ObliqueLaw& o = c.dem.oblique;
  // 2.x / 3.0.x tangential history (the LAMMPS-style total-force rule of that era) is not read.
  if (on && c.scene.angle_deg != 0.0 && dem::velocity_verlet(c.dem.code) && !dem::has_oblique_vv(c.dem.code))
    throw InputError(join_path(path, "impact.angle_deg"),
                     std::string("oblique replays of ") + dem::code_name(c.dem.code) +
                         " are not done (its tangential model of LIGGGHTS <= 3.0.4 is not read); got " +
                         number_text(c.scene.angle_deg));
  if (on && dem.is_object() && dem.contains("tangential")) {
    const std::string key = join_path(path, "dem.tangential");
    if (!liggghts(c.dem.code))
      throw InputError(key, std::string("only for liggghts-luding and liggghts-hysteresis (") +
                                dem::code_name(c.dem.code) + " has one tangential rule, docs/dialects.md)");
    o.model = *optional_choice(dem, "tangential", join_path(path, "dem"), {"history", "tan_luding"}) == "tan_luding"
                  ? dem::TangentialModel::tan_luding
                  : dem::TangentialModel::history;
    // tangential_model_luding_tn.h:79-80 reads kc and f0 from history slots that only model
    // luding registers (normal_model_luding.h:70-73): with hooke/hysteresis it reads slot −1.
    if (o.model == dem::TangentialModel::tan_luding && c.dem.code != dem::Code::liggghts_luding)
      throw InputError(key, "tan_luding needs LIGGGHTS model luding (its kc/f0 history slots); got " +
                                std::string(dem::code_name(c.dem.code)));
  }
  const bool tan_luding = on && o.model == dem::TangentialModel::tan_luding;
  for (const char* k : {"coeffFrictionStiffness", "FrictionViscosity"})
    if (on && contact.is_object() && contact.contains(k) && !tan_luding)  // continuum: fit/tangential.hpp
      throw InputError(join_path(cp, k), std::string("a ratio property of LIGGGHTS tan_luding, read only with "
                                                     "dem.code liggghts-luding and dem.tangential tan_luding; got ") +
                                             show(contact.at(k)));
  if (tan_luding) {
    o.stiffness_ratio = ratio(contact, cp, "coeffFrictionStiffness");
    o.viscosity_ratio = ratio(contact, cp, "FrictionViscosity");
    o.dynamic_ratio = ratio(contact, cp, "FluidViscosity");  // μd/μs (the LIGGGHTS name)
  }
  resolve_rolling(c, contact, dem, path);
  o.tangential_damping = optional_switch(contact, "tangential_damping", cp).value_or(true);
  const bool two_sevenths = conventions.is_object() && conventions.contains("tangential_stiffness") &&
                            conventions.at("tangential_stiffness") == "two_sevenths";
  o.two_sevenths = two_sevenths;
  // LIGGGHTS and Aspherix take kt = kn = k1 (normal_model_luding.h:121): the convention would be
  // ignored by the replay of an oblique impact.
  if (on && two_sevenths && c.scene.angle_deg != 0.0 && dem::velocity_verlet(c.dem.code) &&
      c.dem.code != dem::Code::mercurydpm)
    throw InputError(join_path(path, "conventions.tangential_stiffness"),
                     std::string("two_sevenths, but ") + dem::code_name(c.dem.code) +
                         " takes kt = k1 (give dem.tangential tan_luding and contact.coeffFrictionStiffness)");
}

}  // namespace luding::io
