#include "app/synth.hpp"

#include <cmath>

#include "engine/collide.hpp"
#include "engine/pull_off.hpp"
#include "io/error.hpp"
#include "fit/damping.hpp"
#include "fit/dem_targets.hpp"
#include "fit/parameters.hpp"
#include "fit/tangential.hpp"
#include "fit/synth.hpp"
#include "io/dem.hpp"
#include "io/json_read.hpp"
#include "io/parameters.hpp"
#include "io/target.hpp"

namespace luding::app {

using namespace io;

using nlohmann::json;

namespace {

// The true value of every fittable parameter, by symbol (the table's Free::yes rows).
// The fittable law parameters; damping (γ_n and its e, eq. 10) only for a damped truth with masses.
json truth_of(const model::LawParams& law, double m_eff) {
  json t = json::object();
  for (fit::Param q : fit::fittable())
    if (q != fit::Param::e && q != fit::Param::gamma_n && !fit::is_tangential(q))  // synth: head-on data
      t[fit::param_symbol(q)] = fit::get(law, q);
  if (law.gamma_n > 0.0 && std::isfinite(m_eff))
    t.update(json{{"gamma_n", law.gamma_n}, {"e", fit::restitution_from_gamma(law.gamma_n, m_eff, law.k1)}});
  return t;
}

const Bound kPositive = Bound::open_closed(0, 1e308);

// sigma (absolute) or relative_sigma (× |exact value|), exactly one.
struct Sigma {
  double absolute = NAN, relative = NAN;
  double at(double exact, const std::string& path) const {
    const double s = std::isnan(absolute) ? relative * std::fabs(exact) : absolute;
    if (!(s > 0.0)) throw InputError(path, "relative_sigma gives sigma 0 here (the exact value is 0): give sigma");
    return s;
  }
};

Sigma parse_sigma(const json& o, const std::string& path, bool allow_relative) {
  Sigma s;
  const bool a = o.contains("sigma"), r = allow_relative && o.contains("relative_sigma");
  if (a == r) throw InputError(path, allow_relative ? "give exactly one of sigma and relative_sigma" : "sigma missing");
  if (a)
    s.absolute = check_bound(join_path(path, "sigma"), kPositive, as_number(o.at("sigma"), join_path(path, "sigma")));
  else
    s.relative = check_bound(join_path(path, "relative_sigma"), kPositive,
                             as_number(o.at("relative_sigma"), join_path(path, "relative_sigma")));
  return s;
}

std::vector<double> positive_list(const json& o, const char* key, const std::string& path) {
  if (!o.contains(key)) return {};
  return parse_velocity_list(o.at(key), join_path(path, key));  // > 0, list or range
}

struct Generator {
  const Case& c;
  bool noise;
  fit::NormalStream normals;
  json targets = json::object();

  model::CollisionResult collide(double v) {
    model::Scene s;
    s.pair = c.pair;
    s.approach_speed = v;
    return engine::collide(c.law, s, c.solver);
  }
  void restitution(const json& o, const std::string& path) {
    reject_unknown_keys(o, path, {"velocities", "sigma"});
    const Sigma sg = parse_sigma(o, path, false);
    for (double v : positive_list(o, "velocities", path)) {
      model::CollisionResult r = collide(v);  // with case.dem: the replay (engine method dem:<code>)
      if (c.dem.on) r.stuck = r.phases.stuck == r.phases.count;  // stuck only when every phase sticks
      const double value = fit::synthetic_value(r.restitution, sg.absolute, noise, r.stuck, normals);
      targets["restitution"].push_back({{"velocity", v}, {"value", value}, {"sigma", sg.absolute}});
    }
  }
  void pull_off(const json& o, const std::string& path) {
    reject_unknown_keys(o, path, {"preload_forces", "preload_overlaps", "sigma", "relative_sigma"});
    const Sigma sg = parse_sigma(o, path, true);
    for (const char* key : {"preload_forces", "preload_overlaps"}) {
      const bool force = std::string(key) == "preload_forces";
      const auto loads = positive_list(o, key, path);
      for (std::size_t i = 0; i < loads.size(); ++i) {
        engine::Preload load;
        (force ? load.force : load.overlap) = loads[i];
        const double exact = c.dem.on ? fit::dem_pull_off(dem_params(c), load) : engine::pull_off(c.law, load);
        const double s = sg.at(exact, join_path(join_path(path, key), i));
        targets["pull_off"].push_back({{force ? "preload_force" : "preload_overlap", loads[i]},
                                       {"value", fit::synthetic_value(exact, s, noise, false, normals)},
                                       {"sigma", s}});
      }
    }
  }
  void contact_time(const json& o, const std::string& path) {
    if (c.dem.on)
      throw InputError(path,
                       "not synthesised through a DEM replay (case.dem): a dt-aware fit has no contact_time targets");
    reject_unknown_keys(o, path, {"velocities", "sigma", "relative_sigma"});
    const Sigma sg = parse_sigma(o, path, true);
    const auto vs = positive_list(o, "velocities", path);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const std::string p = join_path(join_path(path, "velocities"), i);
      const model::CollisionResult r = collide(vs[i]);
      if (r.stuck) throw InputError(p, "the pair sticks at " + show(json(vs[i])) + " m/s: no contact time exists");
      const double s = sg.at(r.contact_time, p);
      targets["contact_time"].push_back({{"velocity", vs[i]},
                                         {"value", fit::synthetic_value(r.contact_time, s, noise, false, normals)},
                                         {"sigma", s}});
    }
  }
};

}  // namespace

json synthesize(const json& spec, const std::optional<bool>& noise, const std::optional<unsigned long long>& seed) {
  expect_object(spec, "(top level)");
  reject_unknown_keys(spec, "", {"description", "case", "free", "optimizer", "synth"});
  const json& s = require_object(spec, "synth", "");
  reject_unknown_keys(s, "synth", {"seed", "noise", "restitution", "pull_off", "contact_time"});
  const bool collisions = s.contains("restitution") || s.contains("contact_time");
  const Case c = parse_case(require_object(spec, "case", ""), Needs{.mass = collisions}, "case");
  const double seed_value = optional_number(s, "seed", "synth").value_or(1.0);
  if (seed_value < 0 || seed_value != std::floor(seed_value) || seed_value > 1.8e19)
    throw InputError("synth.seed", "must be a non-negative integer, got " + show(s.at("seed")));
  const unsigned long long sd = seed.value_or(static_cast<unsigned long long>(seed_value));
  const bool on = noise.value_or(optional_switch(s, "noise", "synth").value_or(true));
  check_dem(c);
  Generator g{c, on, fit::NormalStream(sd)};
  if (s.contains("restitution")) g.restitution(require_object(s, "restitution", "synth"), "synth.restitution");
  if (s.contains("pull_off")) g.pull_off(require_object(s, "pull_off", "synth"), "synth.pull_off");
  if (s.contains("contact_time")) g.contact_time(require_object(s, "contact_time", "synth"), "synth.contact_time");
  if (g.targets.empty()) throw InputError("synth", "no data requested (restitution, pull_off or contact_time)");
  const json description =
      spec.contains("description") ? require_string(spec, "description", "") : json("synthetic fit target");
  json target{{"description", description},
              {"case", spec.at("case")},
              {"targets", g.targets},
              {"truth", truth_of(c.law, c.pair.m_eff)},
              {"synthetic",
               {{"generator", "ludingcal synth " LUDINGCAL_VERSION},
                {"seed", sd},
                {"noise", on ? "on" : "off"},
                {"method", engine::method_name(c.solver.method)}}}};
  if (spec.contains("free")) {
    // The fit must not start from the truth: the free parameters leave case.contact.
    target["free"] = spec.at("free");
    json removed = json::array();
    json& contact = target["case"]["contact"];
    for (auto it = spec.at("free").begin(); spec.at("free").is_object() && it != spec.at("free").end(); ++it)
      for (const auto& k : contact_keys_of(it.key()))
        if (contact.is_object() && contact.erase(k)) removed.push_back("case.contact." + k);
    target["synthetic"]["removed_from_case"] = removed;
  }
  if (spec.contains("optimizer")) target["optimizer"] = spec.at("optimizer");
  if (spec.contains("free")) parse_target(target);  // the result must be a valid TARGET.json
  return target;
}

}  // namespace luding::app
