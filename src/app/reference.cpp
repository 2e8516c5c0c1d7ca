#include "app/reference.hpp"

#include <algorithm>

#include "app/command.hpp"
#include "app/runs.hpp"
#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/output.hpp"
#include "io/text.hpp"

namespace luding::app {

using namespace io;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// The commands whose results a reference file may pin.
bool replayable(const std::string& command) { return command == "curve" || command == "collide" || command == "sweep"; }

// A sweep reference pins the physics of every point, not solver statistics.
void keep_physics(json& j) {
  for (auto& p : j["points"]) {
    json keep;
    for (const char* k : {"velocity", "restitution", "stuck", "contact_time", "max_overlap", "residual_overlap"})
      keep[k] = p[k];
    if (p.contains("angle_deg"))  // sweep.angles: the oblique outcome of each angle too
      for (const char* k : {"angle_deg", "restitution_tangential", "rebound_angle_deg"}) keep[k] = p.value(k, json());
    p = keep;
  }
}
}  // namespace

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
  if (!replayable(command)) throw InputError(file.string() + ".command", "cannot replay \"" + command + "\"");
  const Command& cmd = app::command(command);
  Request r;  // the options are the command's own, checked as such (exit 2 naming the key)
  r.values = values_from_json(cmd, ref.value("options", json::object()), where + ".options");
  r.source = (file.parent_path() / case_file).string();
  r.doc = in_source(r, [&] { return read_json_file(r.source); });
  json result = cmd.run(r).doc;
  if (command == "sweep") keep_physics(result);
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

}  // namespace luding::app
