// Friction calibration data of TARGET.json (docs/fit.md "Friction calibration", issue 22 item 4):
//   targets.restitution_tangential, targets.rebound_angle:
//     {"speed": |v|, "points": [{"angle_deg": θ, "value": x, "sigma": s}, ...]} or an array of such
//     blocks (one per impact speed), θ from the normal, the normal approach speed |v| cos θ;
//   targets.restitution entries with angle_deg: e_n of an oblique impact, `velocity` the normal
//     approach speed as in case.impact.velocity, or `speed` the impact speed |v|.
// Every value is checked here with the key that gave it (exit 2).
#include <algorithm>
#include <cmath>
#include <string>

#include "dem.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "limits.hpp"
#include "model/parameter_table.hpp"
#include "number_format.hpp"
#include "parameters.hpp"
#include "target.hpp"
#include "text.hpp"

namespace luding::io {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxPoints = 100000;
const Bound kAngle = Bound::closed_open(0, 90);  // as case.impact.angle_deg: 0 ≤ θ < 90°
const Bound kPositive = Bound::open_closed(0, 1e308);

double need(const json& o, const char* key, const std::string& path) {
  if (!o.contains(key)) throw InputError(join_path(path, key), "missing");
  return as_number(o.at(key), join_path(path, key));
}

// The physical range of each quantity (the first-contact frame, model/oblique.hpp).
void check_value(const std::string& quantity, double v, const std::string& path) {
  if (quantity == "restitution_tangential" && !(v >= -1.0 && v <= 1.0))
    throw InputError(path, "a tangential restitution lies in [-1, 1] (|u_out| <= |u_in|), got " + number_text(v));
  if (quantity == "rebound_angle" && !(v > -90.0 && v < 90.0))
    throw InputError(path, "a rebound angle from the normal lies in (-90, 90) degrees, got " + number_text(v) +
                               " (give degrees, measured from the normal)");
}

// One block {"speed", "points"}: its points appended to t.oblique, indexed on from `index`.
void parse_block(const json& b, const std::string& path, const std::string& quantity, int& index, Target& t) {
  expect_object(b, path);
  reject_unknown_keys(b, path, {"speed", "points"});
  const double speed = limits::velocity(join_path(path, "speed"), need(b, "speed", path));
  const std::string pp = join_path(path, "points");
  if (!b.contains("points")) throw InputError(pp, "missing (the data: [{\"angle_deg\", \"value\", \"sigma\"}, ...])");
  const json& a = b.at("points");
  if (!a.is_array() || a.empty()) throw InputError(pp, "must be a non-empty array of objects, got " + show(a));
  if (a.size() > kMaxPoints) throw InputError(pp, "too many entries (> 100000)");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = join_path(pp, i);
    expect_object(a[i], p);
    reject_unknown_keys(a[i], p, {"angle_deg", "value", "sigma"});
    ObliqueDatum d;
    d.quantity = quantity;
    d.index = index++;
    d.path = p;
    d.angle_deg = check_bound(join_path(p, "angle_deg"), kAngle, need(a[i], "angle_deg", p));
    if (d.angle_deg == 0.0)
      throw InputError(join_path(p, "angle_deg"), "0 is head-on: " + quantity + " needs an oblique impact (> 0)");
    d.normal_speed = speed * std::cos(d.angle_deg * M_PI / 180.0);
    d.value = need(a[i], "value", p);
    check_value(quantity, d.value, join_path(p, "value"));
    d.sigma = check_bound(join_path(p, "sigma"), kPositive, need(a[i], "sigma", p));
    t.oblique.push_back(d);
  }
}

void parse_quantity(const json& targets, const char* key, Target& t) {
  if (!targets.contains(key)) return;
  const std::string path = join_path("targets", key);
  const json& v = targets.at(key);
  int index = 0;
  if (v.is_object()) return parse_block(v, path, key, index, t);
  if (!v.is_array() || v.empty())
    throw InputError(path, "must be {\"speed\", \"points\"} or a non-empty array of such blocks, got " + show(v));
  for (std::size_t i = 0; i < v.size(); ++i) parse_block(v[i], join_path(path, i), key, index, t);
}

// A dem case replays each datum at its angle: the replay must accept an oblique impact (check_dem
// is the one place that says which replays do), else exit 2 naming the datum.
void check_replayable(const Target& t) {
  if (!t.c.dem.on) return;
  for (const ObliqueDatum& d : t.oblique) {
    Case probe = t.c;
    probe.scene.angle_deg = d.angle_deg;
    try {
      check_dem(probe);
    } catch (const InputError& e) {
      throw InputError(join_path(d.path, "angle_deg"), "this oblique datum cannot be replayed by case.dem: " + e.message());
    }
  }
}

}  // namespace

void parse_oblique_targets(const json& targets, Target& t) {
  parse_quantity(targets, "restitution_tangential", t);
  parse_quantity(targets, "rebound_angle", t);
}

void move_oblique_restitution(Target& t) {
  std::vector<RestitutionDatum> head_on;
  for (std::size_t i = 0; i < t.restitution.size(); ++i) {
    RestitutionDatum d = t.restitution[i];
    d.index = int(i);
    if (d.angle_deg == 0.0) {
      head_on.push_back(d);
      continue;
    }
    ObliqueDatum o;
    o.quantity = "restitution";
    o.index = int(i);
    o.path = join_path("targets.restitution", i);
    o.normal_speed = d.velocity;
    o.angle_deg = d.angle_deg;
    o.value = d.value;
    o.sigma = d.sigma;
    t.oblique.push_back(o);
  }
  t.restitution = std::move(head_on);
  check_replayable(t);
}

void refuse_rolling(const json& free) {
  const model::ParameterRow& r = model::row("mu_r");
  for (const std::string key : {r.symbol, r.name})
    if (free.is_object() && free.contains(key))
      throw InputError(join_path("free", key),
                       "rolling resistance is not in the continuum engine (no engine has a rolling model; " +
                           std::string(r.name) + " must be 0), so it cannot be fitted");
}

// With `dem`, a free k_t/k1 or γ_t/γ_n must reach the code's replay: LIGGGHTS tan_luding takes both
// (its ratio properties, engine/replay_oblique_vv.cpp), Woo both (ktDivKn, viscT), Yade k_t only
// (ks; it shears with G0 = γn); LIGGGHTS history, Aspherix and MercuryDPM fix k_t and γ_t.
void refuse_unreplayed(const Target& t, const model::ParameterRow& r, const std::string& path) {
  if (!t.c.dem.on || &r == &model::row("mu")) return;
  const dem::Code c = t.c.dem.code;
  const bool tan_luding = c == dem::Code::liggghts_luding && t.c.dem.oblique.model == dem::TangentialModel::tan_luding;
  const bool kt = &r == &model::row("kt_k1");
  if (tan_luding || c == dem::Code::woo || (kt && c == dem::Code::yade)) return;
  throw InputError(path, std::string("the ") + dem::code_name(c) + " replay does not take " +
                             (kt ? "k_t/k1" : "gamma_t/gamma_n") + " from the fit (" +
                             (c == dem::Code::yade ? "Yade shears with G0 = gamma_n"
                                                   : "the code fixes it; give dem.tangential tan_luding with "
                                                     "liggghts-luding") +
                             ", docs/dialects.md)");
}

// A free tangential parameter must act: γ_t/γ_n needs tangential damping and a γ_n to scale
// (e < 1 or e free); any of them needs oblique data (head-on impacts have no tangential motion).
void check_tangential_free(const json& contact, const Target& t) {
  for (const FreeBound& f : t.free) {
    const model::ParameterRow& r = f.param.spec();
    const bool tangential = &r == &model::row("mu") || &r == &model::row("kt_k1") || &r == &model::row("gt_gn");
    if (!tangential) continue;
    const std::string path = join_path("free", f.symbol());
    if (t.oblique.empty())
      throw InputError(path, "needs oblique data (targets.restitution_tangential, targets.rebound_angle or "
                             "restitution with angle_deg): head-on impacts have no tangential motion");
    if (&r == &model::row("kt_k1") && !contact.contains(r.name) && t.c.law.tangential.kt_ratio != 1.0)
      throw InputError(path, "case.conventions.tangential_stiffness two_sevenths fixes k_t = 2/7 k1: remove it to "
                             "fit k_t/k1 (coeffFrictionStiffness)");
    refuse_unreplayed(t, r, path);
    if (&r != &model::row("gt_gn")) continue;
    if (!optional_switch(contact, "tangential_damping", "case.contact").value_or(true)) throw InputError(path, "case.contact.tangential_damping is off: gamma_t = 0 whatever gt_gn");
    const bool e_free = std::any_of(t.free.begin(), t.free.end(), [](const FreeBound& g) {
      return g.param == fit::Param::e || g.param == fit::Param::gamma_n;
    });
    if (!e_free && !(t.c.law.gamma_n > 0.0))
      throw InputError(path, "gamma_t = gt_gn gamma_n and gamma_n is 0 here (no coefficientRestitution < 1, e not "
                             "free): gt_gn has no effect");
  }
}

}  // namespace luding::io
