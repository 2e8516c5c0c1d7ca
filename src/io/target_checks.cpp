#include "target_checks.hpp"

#include <algorithm>
#include <cmath>

#include "error.hpp"
#include "fit/text.hpp"
#include "model/stiffness.hpp"

namespace luding::io {

namespace {

using fit::num;

std::string body_path(std::size_t i, const char* key) { return "case.bodies[" + std::to_string(i) + "]." + key; }

// Density and radius of each sphere: SI expected; the likely slip named.
void body_warnings(const Target& t, std::vector<std::string>& w) {
  for (std::size_t i = 0; i < t.c.bodies.size(); ++i) {
    const Body& b = t.c.bodies[i];
    if (b.wall) continue;
    if (b.density < kMinDensity)
      w.push_back("units: " + body_path(i, "density") + " = " + num(b.density, 6) +
                  " kg/m^3 is below 100 kg/m^3: g/cm^3 typed as kg/m^3? (" + num(b.density, 6) +
                  " g/cm^3 = " + num(1000.0 * b.density, 6) + " kg/m^3)");
    else if (b.density > kMaxDensity)
      w.push_back("units: " + body_path(i, "density") + " = " + num(b.density, 6) +
                  " kg/m^3 is above 25000 kg/m^3, denser than any solid (osmium: 22590): g/m^3 or another unit typed "
                  "as kg/m^3?");
    if (b.radius > kMaxRadius)
      w.push_back("units: " + body_path(i, "radius") + " = " + num(b.radius, 6) +
                  " m is above 0.05 m: mm typed as m? (" + num(b.radius, 6) + " mm = " + num(1e-3 * b.radius, 6) +
                  " m)");
    else if (b.radius < kMinRadius)
      w.push_back("units: " + body_path(i, "radius") + " = " + num(b.radius, 6) +
                  " m is below 1e-7 m (100 nm): a unit converted twice? (radius in metres expected)");
  }
}

// Impact velocities above 100 m/s: mm/s typed as m/s (the restitution and contact-time lists).
template <class D>
void velocity_warnings(const std::vector<D>& data, const char* list, std::vector<std::string>& w) {
  std::string at;
  int n = 0;
  double first = NAN;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (data[i].velocity > kMaxVelocity) {
      at += (n ? ", " : "") + std::to_string(i);
      if (n++ == 0) first = data[i].velocity;
    }
  if (n == 0) return;
  w.push_back("units: targets." + std::string(list) + "[" + at + "].velocity (" + num(first, 6) +
              (n > 1 ? " m/s, ..." : " m/s") + ") above 100 m/s: mm/s typed as m/s? (" + num(first, 6) +
              " mm/s = " + num(1e-3 * first, 6) + " m/s)");
}

// e = |v_out|/|v_in| of a passive contact is at most 1 (the law has no energy source).
void check_restitution(const Target& t) {
  for (std::size_t i = 0; i < t.restitution.size(); ++i)
    if (t.restitution[i].value > 1.0)
      throw InputError("targets.restitution[" + std::to_string(i) + "].value",
                       num(t.restitution[i].value, 6) +
                           " is above 1: e > 1 is not reachable by any parameter set (a passive contact returns "
                           "at most the energy it gets); check the datum (a percentage? v_out/v_in inverted?) or "
                           "write noise near 1 as 1 with its sigma");
}

// |pull-off| above the peak force of the fastest impact on the Hertz-equivalent spring: a force
// in µN or mN typed as N (a real pull-off is far below the impact forces of the same beads).
void check_pull_off(const Target& t) {
  const double scale = hertz_force_scale(t);
  if (!std::isfinite(scale)) return;
  for (std::size_t i = 0; i < t.pull_off.size(); ++i) {
    const double f = t.pull_off[i].value;
    if (std::fabs(f) > scale)
      throw InputError("targets.pull_off[" + std::to_string(i) + "].value",
                       num(f, 6) + " N is larger in magnitude than the Hertz force scale of the data, " + num(scale) +
                           " N (the peak force of the fastest impact on the Hertz-equivalent spring, eq. 1): "
                           "µN typed as N? (" +
                           num(f, 6) + " µN = " + num(1e-6 * f, 6) + " N; forces are in N)");
  }
}

bool is_free(const Target& t, fit::Param q) {
  return std::any_of(t.free.begin(), t.free.end(), [&](const FreeBound& f) { return f.param == q; });
}

}  // namespace

double hertz_force_scale(const Target& t) {
  double v = 0.0;
  for (const auto& d : t.restitution) v = std::max(v, d.velocity);
  for (const auto& d : t.contact_time) v = std::max(v, d.velocity);
  const double m = t.c.pair.m_eff, r = t.c.pair.r_eff;
  if (!(t.y_eff > 0.0 && m > 0.0 && r > 0.0 && v > 0.0)) return NAN;
  return v * std::sqrt(m * model::k1_from_characteristic_velocity(t.y_eff, r, m, v));
}

std::vector<std::string> check_units(const Target& t) {
  check_restitution(t);
  check_pull_off(t);
  std::vector<std::string> w;
  body_warnings(t, w);
  velocity_warnings(t.restitution, "restitution", w);
  velocity_warnings(t.contact_time, "contact_time", w);
  return w;
}

void check_dem_capabilities(const Target& t) {
  if (!t.c.dem.on) return;
  const std::string code = dem::code_name(t.c.dem.code);
  // docs/dialects.md: for a non-sphere Yade sets a = 0, so δ* = δ0* = 0 and the wall contact is
  // an elastic kp spring with a dashpot.
  if (dem::traits(t.c.dem.code).wall.reach == dem::WallReach::zero && t.c.bodies.size() > 1 && t.c.bodies[1].wall)
    for (const fit::Param s : {fit::Param::kp, fit::Param::kc, fit::Param::phi_f, fit::Param::f0})
      if (is_free(t, s))
        throw InputError(std::string("free.") + fit::param_symbol(s),
                         "cannot be fitted through yade with a wall: Yade's sphere-wall Luding contact has no "
                         "plasticity and no adhesion (a = 0 for a non-sphere, so delta* = 0: an elastic kp spring "
                         "with a dashpot, docs/dialects.md), so " +
                             std::string(fit::param_symbol(s)) +
                             " has no effect there; fit the wall in another code (case.dem.code mercurydpm, "
                             "liggghts-luding, woo), a sphere-sphere pair in yade, or only the damping (free e)");
  if (is_free(t, fit::Param::f0) && !dem::has_f0(t.c.dem.code))
    throw InputError("free.f0", code +
                                    " has no pull-off force f0 in its routine (only liggghts-luding and aspherix "
                                    "have one): remove f0 from free, or fit through case.dem.code liggghts-luding");
}

void check_export_capabilities(const Target& t, const std::optional<std::string>& code) {
  if (code != "lammps") return;
  // dem/exports.cpp: LAMMPS granular has no hysteretic-linear normal model and exports only the
  // elastic limit kp = k1, kc = 0, f0 = 0, which a Luding contact (kp > k1, model.md §2) never is:
  // refused before the fit rather than after it, naming the first free parameter LAMMPS lacks.
  std::string key = "--export";
  for (const fit::Param s : {fit::Param::kp, fit::Param::kc, fit::Param::phi_f, fit::Param::f0})
    if (key == "--export" && is_free(t, s)) key = std::string("free.") + fit::param_symbol(s);
  throw InputError(key, std::string(key == "--export" ? "lammps" : "--export lammps") +
                            ": LAMMPS pair_style granular has no Luding (hysteretic-linear) normal model, it takes "
                            "only the elastic limit kp = k1, kc = 0, f0 = 0, and a Luding contact has kp > k1: no "
                            "fitted set can be exported to it; export to liggghts-luding or mercurydpm");
}

}  // namespace luding::io
