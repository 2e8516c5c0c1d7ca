#include "pairs.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "dem.hpp"
#include "dem/exports_multi.hpp"
#include "error.hpp"
#include "export.hpp"
#include "json_read.hpp"
#include "text.hpp"

namespace luding::io {

namespace {
int type_of(const json& types, std::size_t k, const std::string& path) {
  const json& t = types.at(k);
  if (!t.is_number_integer() || t.get<long>() < 1 || t.get<long>() > 64)
    throw InputError(join_path(path, k), "must be an atom type, an integer in [1, 64], got " + show(t));
  return int(t.get<long>());
}

// What a type is, from the pair's bodies: a wall, or a particle with its radius and density.
struct TypeBody {
  bool wall = false;
  json radius, density;
  bool operator!=(const TypeBody& o) const { return wall != o.wall || radius != o.radius || density != o.density; }
};
TypeBody body_of(const json& bodies, std::size_t k) {
  if (!bodies.is_array() || bodies.size() <= k || !bodies.at(k).is_object()) return {};
  const json& b = bodies.at(k);
  return {b.value("wall", false), b.value("radius", json()), b.value("density", json())};
}

PairTarget one_pair(const json& p, std::size_t k, const json& top) {
  const std::string path = join_path("pairs", k);
  expect_object(p, path);
  reject_unknown_keys(p, path, {"name", "types", "case", "free", "targets", "optimizer", "description"});
  PairTarget t;
  t.index = k;
  t.name = require_string(p, "name", path).get<std::string>();
  if (!p.contains("types") || !p.at("types").is_array() || p.at("types").size() != 2)
    throw InputError(join_path(path, "types"), "must be [i, j], two atom types");
  t.i = type_of(p.at("types"), 0, join_path(path, "types"));
  t.j = type_of(p.at("types"), 1, join_path(path, "types"));
  json target = json::object();
  for (const char* key : {"case", "free", "targets"}) {
    if (!p.contains(key)) throw InputError(join_path(path, key), "missing");
    target[key] = p.at(key);
  }
  target["optimizer"] = p.contains("optimizer") ? p.at("optimizer") : top.value("optimizer", json::object());
  target["description"] = top.value("description", std::string()) + " [pair " + t.name + "]";
  t.target = std::move(target);
  return t;
}

void check_types(const std::vector<PairTarget>& pairs) {
  std::map<int, TypeBody> seen;
  std::set<std::pair<int, int>> done;
  for (const PairTarget& p : pairs) {
    const std::string path = join_path("pairs", p.index);
    if (!done.insert({std::min(p.i, p.j), std::max(p.i, p.j)}).second)
      throw InputError(join_path(path, "types"), "the pair of types [" + std::to_string(p.i) + ", " +
                                                     std::to_string(p.j) + "] is given twice");
    const json& bodies = p.target.at("case").value("bodies", json());
    for (std::size_t b = 0; b < 2; ++b) {
      const int type = b == 0 ? p.i : p.j;
      const TypeBody tb = body_of(bodies, b);
      if (b == 0 && tb.wall) throw InputError(join_path(path, "case.bodies[0]"), "body 1 of a pair cannot be a wall (put the wall second)");
      if (seen.count(type) && seen.at(type) != tb)
        throw InputError(join_path(path, "case.bodies[" + std::to_string(b) + "]"),
                         "atom type " + std::to_string(type) + " is a different body in another pair (one wall or one radius and density per type)");
      seen[type] = tb;
    }
  }
}
}  // namespace

bool has_pairs(const json& j) { return j.is_object() && j.contains("pairs"); }

std::vector<PairTarget> split_pairs(const json& j) {
  reject_unknown_keys(j, "", {"description", "pairs", "shared", "optimizer"});
  if (!j.at("pairs").is_array() || j.at("pairs").empty())
    throw InputError("pairs", "must be a non-empty list of {name, types, case, free, targets}");
  std::vector<PairTarget> out;
  std::set<std::string> names;
  for (std::size_t k = 0; k < j.at("pairs").size(); ++k) {
    out.push_back(one_pair(j.at("pairs").at(k), k, j));
    if (!names.insert(out.back().name).second)
      throw InputError(join_path(join_path("pairs", k), "name"), "\"" + out.back().name + "\" is given twice");
  }
  check_types(out);
  return out;
}

namespace {
fit::Param shared_symbol(const json& v, const std::string& path) {
  const std::optional<fit::Param> q = v.is_string() ? fit::param_from_symbol(v.get<std::string>()) : std::nullopt;
  if (q) return *q;
  std::string names;
  for (fit::Param p : fit::fittable()) names += std::string(names.empty() ? "" : ", ") + fit::param_symbol(p);
  throw InputError(path, "must be a fittable parameter (" + names + "), got " + show(v));
}

// {"symbol", "pairs": [names]}: the pairs' indices.
fit::SharedParameter shared_entry(const json& e, const std::string& path, const std::vector<PairTarget>& pairs) {
  if (!e.is_object()) return {shared_symbol(e, path), {}};
  reject_unknown_keys(e, path, {"symbol", "pairs"});
  if (!e.contains("symbol")) throw InputError(join_path(path, "symbol"), "missing");
  fit::SharedParameter sp{shared_symbol(e.at("symbol"), join_path(path, "symbol")), {}};
  const json& names = e.contains("pairs") ? e.at("pairs") : json();
  if (!names.is_array() || names.empty())
    throw InputError(join_path(path, "pairs"), "must be a non-empty list of pair names, got " + show(names));
  for (std::size_t m = 0; m < names.size(); ++m) {
    const auto it = std::find_if(pairs.begin(), pairs.end(), [&](const PairTarget& p) { return json(p.name) == names[m]; });
    if (it == pairs.end()) throw InputError(join_path(join_path(path, "pairs"), m), show(names[m]) + " is not the name of a pair");
    sp.pairs.push_back(std::size_t(it - pairs.begin()));
  }
  return sp;
}
}  // namespace

std::vector<fit::SharedParameter> shared_parameters(const json& j, const std::vector<PairTarget>& pairs) {
  std::vector<fit::SharedParameter> out;
  if (!j.contains("shared")) return out;
  const json& s = j.at("shared");
  if (!s.is_array() || s.empty())
    throw InputError("shared", "must be a non-empty list of parameter symbols or {symbol, pairs}, got " + show(s));
  for (std::size_t k = 0; k < s.size(); ++k) {
    out.push_back(shared_entry(s[k], join_path("shared", k), pairs));
    for (std::size_t t = 0; t < k; ++t)
      for (std::size_t p = 0; p < pairs.size(); ++p)
        if (out[t].param == out[k].param && out[t].applies(p) && out[k].applies(p))
          throw InputError(join_path("shared", k), "\"" + std::string(fit::param_symbol(out[k].param)) +
                                                       "\" is shared twice by pair \"" + pairs[p].name + "\" (see shared[" +
                                                       std::to_string(t) + "])");
  }
  return out;
}

json pairs_result(const std::vector<PairBlock>& blocks) {
  json j = {{"ludingcal", {{"version", LUDINGCAL_VERSION}, {"command", "fit"}}}, {"pairs", json::array()}};
  for (const PairBlock& b : blocks) {
    json r = b.result;
    r["name"] = b.pair.name;
    r["types"] = {b.pair.i, b.pair.j};
    j["pairs"].push_back(std::move(r));
  }
  return j;
}

bool is_pairs_result(const json& d) {
  return d.is_object() && d.contains("pairs") && d.at("pairs").is_array() && d.contains("ludingcal") &&
         d.at("ludingcal").is_object() && d.at("ludingcal").value("command", "") == "fit";
}

std::string export_pairs(const json& result, const std::string& target, std::optional<double> dt,
                         std::vector<std::string>* shift) {
  std::vector<dem::PairExport> pairs;
  std::vector<std::string> notes;  // the replayed shift in e, pair by pair (export_at's lines)
  std::map<int, bool> wall;  // type → wall
  int n = 0;
  for (std::size_t k = 0; k < result.at("pairs").size(); ++k) {
    const json& b = result.at("pairs").at(k);
    const std::string path = join_path("pairs", k);
    if (!b.contains("types") || !b.at("types").is_array() || b.at("types").size() != 2)
      throw InputError(join_path(path, "types"), "missing: not a `fit` result of a TARGET with pairs");
    const ExportSource s = export_source_of(b, path);
    dem::PairExport p{b.value("name", "pair " + std::to_string(k + 1)), b.at("types")[0].get<int>(),
                      b.at("types")[1].get<int>(), export_input(s.c, target)};
    p.in.dt = export_step(s, dt);
    if (s.c.dem.on) {
      p.in.assumed = dem::ExportInput::Assumed::replay;
      p.in.assumed_dt = dem_dt(s.c);
    }
    std::vector<std::string> lines;
    export_at(s, target, dt, &lines);  // the pair's own export at this step: only its shift lines are kept
    for (const std::string& l : lines) notes.push_back(p.name + ": " + l);
    wall[p.i] = false;
    wall[p.j] = p.in.wall;
    n = std::max({n, p.i, p.j});
    pairs.push_back(std::move(p));
  }
  std::set<std::pair<int, int>> have;
  for (const auto& p : pairs) have.insert({std::min(p.i, p.j), std::max(p.i, p.j)});
  for (int a = 1; a <= n; ++a)
    for (int b = a; b <= n; ++b) {
      if (!wall.count(a) || !wall.count(b))
        throw InputError("pairs", "atom type " + std::to_string(!wall.count(a) ? a : b) + " is in no pair (types are 1 … " + std::to_string(n) + ")");
      if (wall.at(a) && wall.at(b)) continue;  // two walls never meet
      if (!have.count({a, b}))
        throw InputError("pairs", "no fitted pair for types [" + std::to_string(a) + ", " + std::to_string(b) +
                                      "]: every pair of types that can touch needs its data");
    }
  std::string text = dem::export_pairs_text(pairs, n);
  for (const std::string& l : notes) text += std::string(dem::comment_marker(target)) + " " + l + "\n";
  if (shift) *shift = notes;
  return text;
}

}  // namespace luding::io
