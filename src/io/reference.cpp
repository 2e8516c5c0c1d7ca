#include "reference.hpp"

#include <algorithm>

#include "command_results.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "output.hpp"

namespace luding::io {

namespace fs = std::filesystem;
using nlohmann::json;

const std::map<std::string, ReplayEntry>& replays() {
  static const std::map<std::string, ReplayEntry> table = {
      {"curve",
       {Needs{.path = true}, [](Case& c, const json& opt) { return curve_result(c, opt.value("points", 0)); }}},
      {"collide", {Needs{.mass = true, .impact = true}, [](Case& c, const json&) { return collide_result(c); }}},
      {"sweep",
       {Needs{.mass = true, .sweep = true},
        [](Case& c, const json&) {
          // Pin the physics of every point, not solver statistics.
          json j = sweep_result(c, engine::SweepOptions{});
          for (auto& p : j["points"]) {
            json keep;
            for (const char* k :
                 {"velocity", "restitution", "stuck", "contact_time", "max_overlap", "residual_overlap"})
              keep[k] = p[k];
            if (p.contains("angle_deg"))  // sweep.angles: the oblique outcome of each angle too
              for (const char* k : {"angle_deg", "restitution_tangential", "rebound_angle_deg"}) keep[k] = p.value(k, json());
            p = keep;
          }
          return j;
        }}},
  };
  return table;
}

namespace {
// Keep the fields the reference pins (its "fields" list) out of a full result.
json pick(const json& result, const json& fields) {
  json out = json::object();
  for (const auto& f : fields) {
    if (!result.contains(f.get<std::string>()))
      throw InputError("fields", "no result field " + show(f) + " to compare");
    out[f.get<std::string>()] = result.at(f.get<std::string>());
  }
  return out;
}

// The replay's options, checked like the command's own options (exit 2 naming the key): an
// object; for curve only `points`, an integer in [0, kMaxCurveDensity] as `--points`.
json replay_options(const json& ref, const std::string& where, const std::string& command) {
  const json options = ref.value("options", json::object());
  const std::string path = where + ".options";
  if (!options.is_object()) throw InputError(path, "must be an object, got " + show(options));
  reject_unknown_keys(options, path, command == "curve" ? std::vector<std::string>{"points"} : std::vector<std::string>{});
  if (options.contains("points")) {
    const json& p = options.at("points");
    const bool ok = p.is_number_integer() && p.get<double>() >= 0 && p.get<double>() <= kMaxCurveDensity;
    if (!ok)
      throw InputError(path + ".points",
                       "must be an integer in [0, " + std::to_string(kMaxCurveDensity) + "], got " + show(p));
  }
  return options;
}

}  // namespace

std::vector<Mismatch> check_reference_file(const fs::path& file, bool regenerate) {
  json ref = read_json_file(file.string());
  reject_unknown_keys(
      ref, file.filename().string(),
      {"description", "command", "case_file", "options", "fields", "tolerance", "generated_by", "source", "expected"});
  const std::string where = file.filename().string();
  const std::string command = require_string(ref, "command", where).get<std::string>();
  const std::string case_file = require_string(ref, "case_file", where).get<std::string>();
  if (!ref.contains("fields") || !ref.at("fields").is_array() ||
      !std::all_of(ref.at("fields").begin(), ref.at("fields").end(), [](const json& f) { return f.is_string(); }))
    throw InputError(where + ".fields", "must be an array of result field names");
  if (!regenerate) {
    require_object(ref, "expected", where);
    const json& tol = require_object(ref, "tolerance", where);
    for (const char* k : {"rel", "abs"})
      if (tol.contains(k)) as_number(tol.at(k), where + ".tolerance." + k);
  }
  if (!replays().count(command)) throw InputError(file.string() + ".command", "cannot replay \"" + command + "\"");
  const ReplayEntry& entry = replays().at(command);
  const json options = replay_options(ref, where, command);
  Case c = load_case((file.parent_path() / case_file).string(), entry.needs);
  const json result = entry.run(c, options);
  const json actual = pick(result, ref.at("fields"));
  if (regenerate) {
    ref["expected"] = actual;
    ref["generated_by"] =
        "ludingcal check --regenerate " + file.parent_path().string() + " (ludingcal " LUDINGCAL_VERSION ")";
    write_atomic(file.string(), ref.dump(2) + "\n");
    return {};
  }
  const Tolerance tol{ref.at("tolerance").value("rel", 1e-12), ref.at("tolerance").value("abs", 0.0)};
  return compare(ref.at("expected"), actual, tol);
}

}  // namespace luding::io
