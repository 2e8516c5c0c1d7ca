#include "target.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "error.hpp"
#include "json_read.hpp"
#include "limits.hpp"
#include "model/parameter_table.hpp"
#include "model/stiffness.hpp"
#include "parameters.hpp"
#include "target_checks.hpp"

namespace luding::io {

namespace {

constexpr double kInf = 1e308;
constexpr std::size_t kMaxTargets = 100000;
const Bound kPositive = Bound::open_closed(0, kInf);

double centre(const FreeBound& f) {
  if (!std::isnan(f.start)) return f.start;
  if (std::isnan(f.lo))
    return f.param == fit::Param::f0 ? 0.0 : f.param == fit::Param::phi_f ? 0.05 : 1.0;  // any valid value
  // √lo √hi, not √(lo hi): [1e200, 1e300] would overflow to inf; halves likewise for the mean.
  return f.lo > 0.0 ? std::sqrt(f.lo) * std::sqrt(f.hi) : 0.5 * f.lo + 0.5 * f.hi;
}

// Domain of each symbol (model.md §2): the bounds must stay inside it.
void check_domain(const FreeBound& f, const std::string& path) {
  auto fail = [&](const std::string& what, double x) { throw InputError(path, what + ", got " + show(json(x))); };
  if (!(f.lo < f.hi))
    throw InputError(path, "bounds must satisfy lo < hi, got [" + show(json(f.lo)) + ", " + show(json(f.hi)) + "]");
  const model::Domain& d = f.param.spec().fit_domain;
  auto limit = [](double x) {
    std::ostringstream s;
    s.precision(15);
    s << x;
    return s.str();
  };
  if (!(d.lo_open ? f.lo > d.lo : f.lo >= d.lo))
    fail(std::string("lower bound must be ") + (d.lo_open ? "> " : ">= ") + limit(d.lo), f.lo);
  if (!(d.hi_open ? f.hi < d.hi : f.hi <= d.hi))
    fail(std::string("upper bound must be ") + (d.hi_open ? "< " : "<= ") + limit(d.hi) +
             (d.hi == 0.0 ? " (attractive forces are negative)" : ""),
         f.hi);
  if (!std::isnan(f.start) && !(f.start >= f.lo && f.start <= f.hi))
    throw InputError(join_path(path, "start"), "must lie inside the bounds [" + show(json(f.lo)) + ", " +
                                                   show(json(f.hi)) + "], got " + show(json(f.start)));
  if (f.scale == fit::Scale::log && !(f.lo > 0.0))
    throw InputError(join_path(path, "scale"), "log needs a lower bound > 0");
}

std::pair<double, double> parse_bounds(const json& b, const std::string& path) {
  if (!b.is_array() || b.size() != 2) throw InputError(path, "must be [lo, hi], got " + show(b));
  return {as_number(b[0], join_path(path, 0)), as_number(b[1], join_path(path, 1))};
}

// k1 may be bounded or given a prior by the Hertz-equivalent stiffness of eq. (1).
void parse_hertz(const json& v, const std::string& path, FreeBound& f) {
  for (const char* k : {"hertz_factor", "hertz_prior"}) {
    const auto x = optional_number(v, k, path);
    if (!x) continue;
    if (f.param != fit::Param::k1) throw InputError(join_path(path, k), "only k1 has a Hertz-equivalent value (eq. 1)");
    (std::string(k) == "hertz_factor" ? f.hertz_factor : f.hertz_prior) =
        check_bound(join_path(path, k), {1, 1e6, true, false}, *x);
  }
  if (!std::isnan(f.hertz_factor) && v.contains("bounds"))
    throw InputError(join_path(path, "hertz_factor"), "give either bounds or hertz_factor, not both");
}

// [lo, hi], "auto" or an object; without bounds the fit derives them (docs/fit.md "Bounds").
FreeBound parse_free_entry(const std::string& symbol, const json& v, const std::string& path) {
  FreeBound f;
  f.param = *fit::param_from_symbol(symbol);  // a key of fit_symbols()
  if (v.is_array()) {
    std::tie(f.lo, f.hi) = parse_bounds(v, path);
  } else if (!(v.is_string() && v.get<std::string>() == "auto")) {
    if (!v.is_object()) throw InputError(path, "must be [lo, hi], \"auto\" or an object with bounds, got " + show(v));
    reject_unknown_keys(v, path, {"bounds", "start", "scale", "hertz_factor", "hertz_prior"});
    if (v.contains("bounds")) std::tie(f.lo, f.hi) = parse_bounds(v.at("bounds"), join_path(path, "bounds"));
    f.start = optional_number(v, "start", path).value_or(NAN);
    if (const auto s = optional_choice(v, "scale", path, {"log", "linear", "shifted_log"}))
      f.scale = *s == "log" ? fit::Scale::log : *s == "linear" ? fit::Scale::linear : fit::Scale::shifted_log;
    parse_hertz(v, path, f);
  }
  if (!std::isnan(f.lo)) check_domain(f, path);
  return f;
}

// `free` takes symbols; a manual name gets the symbol to use (a ratio name must not be read as
// the absolute symbol's bounds).
void point_to_symbols(const json& j) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::size_t i = model::row_index(it.key());
    if (i == model::kParameterCount || it.key() == model::kParameters[i].symbol) continue;
    const model::ParameterRow& p = model::kParameters[i];
    const bool fittable = p.free == model::Free::yes;
    throw InputError(join_path("free", it.key()), !fittable ? std::string("cannot be fitted")
                                                  : p.given == model::Given::ratio_to_k1
                                                      ? std::string("free takes symbols: use \"") + p.symbol +
                                                            "\" with absolute bounds in N/m (not the ratio to k1)"
                                                      : std::string("free takes symbols: use \"") + p.symbol + "\"");
  }
}

std::string symbol_list() {
  std::string s;
  for (const auto& x : fit_symbols()) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<FreeBound> parse_free(const json& j) {
  expect_object(j, "free");
  if (j.empty()) throw InputError("free", "must list at least one parameter (" + symbol_list() + ")");
  refuse_rolling(j);
  point_to_symbols(j);
  reject_unknown_keys(j, "free", fit_symbols());
  std::vector<FreeBound> out;
  for (const auto& s : fit_symbols())  // output order, whatever the file's order
    if (j.contains(s)) out.push_back(parse_free_entry(s, j.at(s), join_path("free", s)));
  return out;
}

// One list of target objects with the given keys; `read` fills the datum of entry i.
template <class T, class F>
std::vector<T> parse_list(const json& t, const char* name, const std::vector<std::string>& keys, F read) {
  std::vector<T> out;
  if (!t.contains(name)) return out;
  const std::string path = join_path("targets", name);
  const json& a = t.at(name);
  if (!a.is_array()) throw InputError(path, "must be an array of objects, got " + show(a));
  if (a.size() > kMaxTargets) throw InputError(path, "too many entries (> 100000)");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = join_path(path, i);
    expect_object(a[i], p);
    reject_unknown_keys(a[i], p, keys);
    auto need = [&](const char* k) {
      if (!a[i].contains(k)) throw InputError(join_path(p, k), "missing");
      return as_number(a[i].at(k), join_path(p, k));
    };
    auto positive = [&](const char* k) { return check_bound(join_path(p, k), kPositive, need(k)); };
    out.push_back(read(a[i], p, need, positive));
  }
  return out;
}

void parse_targets(const json& t, Target& out) {
  expect_object(t, "targets");
  reject_unknown_keys(t, "targets", {"restitution", "pull_off", "contact_time", "restitution_tangential", "rebound_angle"});
  // An entry with angle_deg is oblique (io/friction_targets.cpp): `velocity` the normal approach
  // speed, or `speed` the impact speed |v| (then velocity = |v| cos θ).
  out.restitution = parse_list<RestitutionDatum>(
      t, "restitution", {"velocity", "speed", "angle_deg", "value", "sigma"},
      [](const json& e, const std::string& p, auto need, auto positive) {
        RestitutionDatum d;
        if (e.contains("angle_deg"))
          d.angle_deg = check_bound(join_path(p, "angle_deg"), Bound::closed_open(0, 90), need("angle_deg"));
        if (e.contains("speed") && (e.contains("velocity") || !e.contains("angle_deg")))
          throw InputError(join_path(p, "speed"), "speed (|v| of an oblique impact) goes with angle_deg, instead of "
                                                  "velocity (the normal approach speed)");
        d.velocity = e.contains("speed") ? positive("speed") * std::cos(d.angle_deg * M_PI / 180.0) : positive("velocity");
        d.value = need("value");
        d.sigma = positive("sigma");
        return d;
      });
  parse_oblique_targets(t, out);
  out.contact_time = parse_list<ContactTimeDatum>(
      t, "contact_time", {"velocity", "value", "sigma"}, [](const json&, const std::string&, auto, auto positive) {
        return ContactTimeDatum{positive("velocity"), positive("value"), positive("sigma")};
      });
  out.pull_off = parse_list<PullOffDatum>(
      t, "pull_off", {"preload_force", "preload_overlap", "value", "sigma"},
      [](const json& e, const std::string& p, auto need, auto positive) {
        PullOffDatum d;
        const bool f = e.contains("preload_force"), o = e.contains("preload_overlap");
        if (f == o) throw InputError(p, "give exactly one of preload_force and preload_overlap");
        (f ? d.preload_force : d.preload_overlap) = positive(f ? "preload_force" : "preload_overlap");
        d.value = need("value");
        if (d.value > 0.0)
          throw InputError(join_path(p, "value"), "must be <= 0: attractive forces are negative (a pull-off of " +
                                                      show(json(d.value)) + " N is written " + show(json(-d.value)) +
                                                      ")");
        d.sigma = positive("sigma");
        return d;
      });
  if (out.restitution.empty() && out.pull_off.empty() && out.contact_time.empty() && out.oblique.empty())
    throw InputError("targets",
                     "no data: give restitution, pull_off, contact_time, restitution_tangential or rebound_angle entries");
  limits::check_target(out);
}

long parse_integer(const json& o, const char* key, const std::string& path, double lo, double hi, long fallback) {
  const auto x = optional_number(o, key, path);
  if (!x) return fallback;
  if (*x != std::floor(*x)) throw InputError(join_path(path, key), "must be an integer, got " + show(o.at(key)));
  return static_cast<long>(check_bound(join_path(path, key), Bound::closed(lo, hi), *x));
}

OptimizerSettings parse_optimizer(const json& j) {
  OptimizerSettings s;
  if (j.is_null()) return s;
  expect_object(j, "optimizer");
  reject_unknown_keys(j, "optimizer",
                      {"algorithm", "max_evaluations", "max_seconds", "seed", "starts", "global_fraction"});
  if (auto t = optional_number(j, "max_seconds", "optimizer"))
    s.max_seconds = check_bound("optimizer.max_seconds", {0, 86400, false, false}, *t);
  if (j.contains("algorithm")) {
    if (!j.at("algorithm").is_string() || j.at("algorithm").get<std::string>().empty())
      throw InputError("optimizer.algorithm",
                       "must be a non-empty string (\"auto\", \"crs2+bobyqa\", ...), got " + show(j.at("algorithm")));
    s.algorithm = j.at("algorithm").get<std::string>();
  }
  s.max_evaluations = parse_integer(j, "max_evaluations", "optimizer", double(kMinEvaluations), double(kMaxEvaluations),
                                    s.max_evaluations);
  s.seed = static_cast<unsigned>(parse_integer(j, "seed", "optimizer", 0, 4294967295.0, s.seed));
  if (j.contains("starts")) s.starts = static_cast<int>(parse_integer(j, "starts", "optimizer", 1, 50, 3));
  if (auto g = optional_number(j, "global_fraction", "optimizer"))
    s.global_fraction = check_bound("optimizer.global_fraction", Bound::closed_open(0, 1), *g);
  return s;
}

// case.contact with a placeholder for each free parameter it does not give (parse_case needs a
// complete contact); those parameters are NaN afterwards, so the fit starts from the box.
json complete_contact(json contact, const std::vector<FreeBound>& free, std::vector<fit::Param>& placeholders) {
  if (!contact.is_object()) return contact;  // parse_case reports it
  for (const auto& f : free) {
    if (f.param == fit::Param::e || f.param == fit::Param::gamma_n) continue;  // damping is optional in a case
    if (f.param == fit::Param::mu || f.param == fit::Param::kt_k1 || f.param == fit::Param::gt_gn)
      continue;  // so is the tangential law
    const auto keys = contact_keys_of(f.symbol());
    if (std::any_of(keys.begin(), keys.end(), [&](const std::string& k) { return contact.contains(k); })) continue;
    placeholders.push_back(f.param);
    if (f.param == fit::Param::kp)
      contact[model::row("kp").name] = 2.0;  // any valid kp > k1
    else
      contact[f.symbol()] = centre(f);
  }
  return contact;
}

// parse_case of the completed case; a refusal of a placeholder names the key the user wrote
// (free.SYMBOL, whose bounds gave it), never case.contact.SYMBOL, which the user did not write.
Case case_with_placeholders(const json& c, const Needs& needs, const std::vector<fit::Param>& placeholders,
                            const std::vector<FreeBound>& free) {
  try {
    return parse_case(c, needs, "case");
  } catch (const InputError& e) {
    for (const auto& f : free)
      if (std::find(placeholders.begin(), placeholders.end(), f.param) != placeholders.end() &&
          e.path() == "case.contact." + (f.param == fit::Param::kp ? std::string(model::row("kp").name) : f.symbol()))
        throw InputError("free." + f.symbol(),
                         "the start the fit takes from these bounds (case.contact does not give " + f.symbol() +
                             ") is refused: " + e.message());
    throw;
  }
}

double number_at(const json& contact, const char* key) {
  return contact.is_object() && contact.contains(key) && contact.at(key).is_number() ? contact.at(key).get<double>()
                                                                                     : NAN;
}

// truth (true parameters of synthetic data) and synthetic (how synth made them).
void parse_metadata(const json& j, Target& t) {
  if (j.contains("truth")) {
    expect_object(j.at("truth"), "truth");
    reject_unknown_keys(j.at("truth"), "truth", fit_symbols());
    for (auto it = j.at("truth").begin(); it != j.at("truth").end(); ++it)
      as_number(it.value(), join_path("truth", it.key()));
    t.truth = j.at("truth");
  }
  if (j.contains("synthetic")) {
    expect_object(j.at("synthetic"), "synthetic");
    t.synthetic = j.at("synthetic");
  }
}

// Y* of the bodies (model.md §1; a wall without a modulus is rigid) and the case's
// characteristicVelocity, for the Hertz-equivalent k1 of eq. (1); a free e starts at the case's
// coefficientRestitution.
void material(const json& contact, Target& t) {
  const auto& b = t.c.bodies;
  const bool yi = !std::isnan(b[0].youngs), yj = !std::isnan(b[1].youngs);
  if (yi && (yj || b[1].wall))
    t.y_eff = model::effective_modulus(model::compliance(b[0].youngs, b[0].poisson),
                                       yj ? model::compliance(b[1].youngs, b[1].poisson) : 0.0);
  t.characteristic_velocity = number_at(contact, model::row("V").name);
  const double e = number_at(contact, model::row("e").name);
  for (auto& f : t.free)
    if (f.param == fit::Param::e && std::isnan(f.start) && e > 0.0 && (std::isnan(f.lo) || (e >= f.lo && e <= f.hi)))
      f.start = e;
}

}  // namespace

std::vector<std::string> contact_keys_of(const std::string& symbol) {
  const model::ParameterRow& p = parameter(symbol);
  std::vector<std::string> keys{p.name, p.symbol};
  if (&p == &model::row("k1")) keys.emplace_back(model::row("V").name);  // k1 by eq. (1)
  return keys;
}

const std::vector<std::string>& fit_symbols() {
  static const std::vector<std::string> s = [] {
    std::vector<std::string> v;
    for (const auto& p : contact_parameters())
      if (p.free == model::Free::yes) v.emplace_back(p.symbol);
    return v;
  }();
  return s;
}

Target parse_target(const json& j) {
  expect_object(j, "(top level)");
  reject_unknown_keys(j, "", {"description", "case", "free", "targets", "optimizer", "truth", "synthetic"});
  Target t;
  if (j.contains("description")) {
    if (!j.at("description").is_string())
      throw InputError("description", "must be a string, got " + show(j.at("description")));
    t.description = j.at("description").get<std::string>();
  }
  if (!j.contains("free")) throw InputError("free", "missing (the parameters to fit, with bounds)");
  t.free = parse_free(j.at("free"));
  if (!j.contains("targets")) throw InputError("targets", "missing (the measured data)");
  parse_targets(j.at("targets"), t);
  t.optimizer = parse_optimizer(j.contains("optimizer") ? j.at("optimizer") : json());
  json c = require_object(j, "case", "");
  std::vector<fit::Param> placeholders;
  // A case without `contact` in a TARGET is an empty one: every parameter then comes from `free`
  // (or is missing, which parse_case names); docs/fit.md "TARGET.json".
  if (!c.contains("contact")) c["contact"] = json::object();
  c["contact"] = complete_contact(c.at("contact"), t.free, placeholders);
  const bool collisions = !t.restitution.empty() || !t.contact_time.empty() || !t.oblique.empty();
  t.c = case_with_placeholders(c, Needs{.mass = collisions}, placeholders, t.free);
  for (const fit::Param s : placeholders) t.c.law.*(s.spec().field) = NAN;
  const json& contact = c.at("contact");
  t.kp_ratio = number_at(contact, model::row("kp").name);
  t.kc_ratio = number_at(contact, model::row("kc").name);
  const double e = number_at(contact, model::row("e").name);
  t.restitution_coefficient = e < 1.0 ? e : NAN;
  if (std::find(placeholders.begin(), placeholders.end(), fit::Param::kp) != placeholders.end()) t.kp_ratio = NAN;
  material(contact, t);
  parse_metadata(j, t);
  t.input_warnings = check_units(t);  // exit 2 for data no parameter set reaches (docs/fit.md)
  move_oblique_restitution(t);
  check_tangential_free(contact, t);
  check_dem_capabilities(t);
  json symbols = json::array();  // by their `free` keys
  for (const fit::Param s : placeholders) symbols.push_back(fit::param_symbol(s));
  t.c.resolved["fit"] = {{"placeholders", symbols}};
  return t;
}

Target load_target(const std::string& file) {
  try {
    return parse_target(read_json_file(file));
  } catch (const InputError& e) {
    throw InputError(e.path(), e.message() + " (in " + printable(file) + ")");
  }
}

}  // namespace luding::io
