#include "cmd_check.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "common.hpp"
#include "io/command_results.hpp"
#include "io/compare.hpp"
#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/output.hpp"

namespace luding::cli {

namespace fs = std::filesystem;
using nlohmann::json;

std::map<std::string, ReplayEntry>& replays() {
  static std::map<std::string, ReplayEntry> table = {
      {"curve", {io::Needs{.path = true}, [](io::Case& c, const json& opt) {
                   return io::curve_result(c, opt.value("points", 0));
                 }}},
      {"collide", {io::Needs{.mass = true, .impact = true}, [](io::Case& c, const json&) { return io::collide_result(c); }}},
      {"sweep", {io::Needs{.mass = true, .sweep = true}, [](io::Case& c, const json&) {
                   // Pin the physics of every point, not solver statistics.
                   json j = io::sweep_result(c, engine::SweepOptions{});
                   for (auto& p : j["points"]) {
                     json keep;
                     for (const char* k : {"velocity", "restitution", "stuck", "contact_time", "max_overlap", "residual_overlap"})
                       keep[k] = p[k];
                     p = keep;
                   }
                   return j;
                 }}},
  };
  return table;
}

CLI::App* setup_check(CLI::App& app, CheckOptions& o) {
  CLI::App* cmd = app.add_subcommand("check", "Compare every reference file in DIR with a fresh run; exit 1 on a mismatch");
  cmd->add_option("dir", o.dir, "Directory of reference files (default: reference)");
  cmd->add_flag("--regenerate", o.regenerate, "Recompute and rewrite the expected values of every file");
  cmd->add_flag("-v,--verbose", o.verbose, "List every file checked");
  return cmd;
}

namespace {
// Keep the fields the reference pins (its "fields" list) out of a full result.
json pick(const json& result, const json& fields) {
  json out = json::object();
  for (const auto& f : fields) {
    if (!result.contains(f.get<std::string>()))
      throw io::InputError("fields", "no result field " + io::show(f) + " to compare");
    out[f.get<std::string>()] = result.at(f.get<std::string>());
  }
  return out;
}

// Runs one reference file; returns its mismatches (regenerating rewrites it instead).
std::vector<io::Mismatch> check_file(const fs::path& file, bool regenerate) {
  json ref = io::read_json_file(file.string());
  io::reject_unknown_keys(ref, file.filename().string(),
                          {"description", "command", "case_file", "options", "fields", "tolerance",
                           "generated_by", "source", "expected"});
  const std::string where = file.filename().string();
  const std::string command = io::require_string(ref, "command", where).get<std::string>();
  const std::string case_file = io::require_string(ref, "case_file", where).get<std::string>();
  if (!ref.contains("fields") || !ref.at("fields").is_array() ||
      !std::all_of(ref.at("fields").begin(), ref.at("fields").end(), [](const json& f) { return f.is_string(); }))
    throw io::InputError(where + ".fields", "must be an array of result field names");
  if (!regenerate) {
    io::require_object(ref, "expected", where);
    const json& tol = io::require_object(ref, "tolerance", where);
    for (const char* k : {"rel", "abs"})
      if (tol.contains(k)) io::as_number(tol.at(k), where + ".tolerance." + k);
  }
  if (!replays().count(command)) throw io::InputError(file.string() + ".command", "cannot replay \"" + command + "\"");
  const ReplayEntry& entry = replays().at(command);
  io::Case c = io::load_case((file.parent_path() / case_file).string(), entry.needs);
  const json result = entry.run(c, ref.value("options", json::object()));
  const json actual = pick(result, ref.at("fields"));
  if (regenerate) {
    ref["expected"] = actual;
    ref["generated_by"] = "ludingcal check --regenerate " + file.parent_path().string() + " (ludingcal " LUDINGCAL_VERSION ")";
    io::write_atomic(file.string(), ref.dump(2) + "\n");
    return {};
  }
  const io::Tolerance tol{ref.at("tolerance").value("rel", 1e-12), ref.at("tolerance").value("abs", 0.0)};
  return io::compare(ref.at("expected"), actual, tol);
}
}  // namespace

int run_check(const CheckOptions& o) {
  int rc = 0;
  const int guard = guarded([&] {
    if (!fs::is_directory(o.dir)) throw io::InputError("", "check: no directory " + o.dir);
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(o.dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::size_t failed = 0;
    for (const auto& f : files) {
      const auto mismatches = check_file(f, o.regenerate);
      failed += !mismatches.empty();
      if (o.verbose || !mismatches.empty())
        std::cerr << (mismatches.empty() ? "ok       " : "MISMATCH ") << f.filename().string() << "\n";
      for (std::size_t i = 0; i < mismatches.size() && i < 10; ++i)
        std::cerr << "    " << mismatches[i].path << ": expected " << mismatches[i].expected << ", got "
                  << mismatches[i].actual << "\n";
    }
    std::cout << json{{"checked", files.size()}, {"failed", failed}, {"regenerated", o.regenerate}}.dump() << "\n";
    if (files.empty()) throw std::runtime_error("check: no reference files in " + o.dir);
    rc = failed ? 1 : 0;
  });
  return guard ? guard : rc;
}

}  // namespace luding::cli
