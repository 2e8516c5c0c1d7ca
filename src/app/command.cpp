// Values and the option helpers of the command table (command.hpp).
#include "app/command.hpp"

#include <algorithm>

#include "app/runs.hpp"
#include "io/case.hpp"
#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/text.hpp"

namespace luding::app {

using nlohmann::json;

std::string Option::cli_name() const {
  if (!flag_name.empty()) return flag_name;
  std::string s = "--" + key;
  for (char& ch : s)
    if (ch == '_') ch = '-';
  return s;
}

const Option* Command::option(std::string_view key) const {
  for (const Option& o : options)
    if (o.key == key) return &o;
  return nullptr;
}

std::optional<long long> Values::integer(const std::string& key) const {
  const auto it = v_.find(key);
  return it == v_.end() ? std::nullopt : std::optional<long long>(it->second.get<long long>());
}
std::optional<double> Values::real(const std::string& key) const {
  const auto it = v_.find(key);
  return it == v_.end() ? std::nullopt : std::optional<double>(it->second.get<double>());
}
std::optional<std::string> Values::text(const std::string& key) const {
  const auto it = v_.find(key);
  return it == v_.end() ? std::nullopt : std::optional<std::string>(it->second.get<std::string>());
}
bool Values::flag(const std::string& key) const {
  const auto it = v_.find(key);
  return it != v_.end() && it->second.get<bool>();
}
std::optional<bool> Values::toggle(const std::string& key) const {
  const auto it = v_.find(key);
  return it == v_.end() ? std::nullopt : std::optional<bool>(it->second.get<bool>());
}

std::string range_message(const Option& o, const std::string& got) {
  return "must be an integer in [" + std::to_string(o.lo) + ", " + std::to_string(o.hi) + "]" + o.range_note +
         ", got " + got;
}

namespace {
json checked_value(const Option& o, const json& v, const std::string& path) {
  switch (o.kind) {
    case OptionKind::integer: {
      const bool ok = v.is_number_integer() && v.get<double>() >= double(o.lo) && v.get<double>() <= double(o.hi);
      if (!ok) throw io::InputError(path, range_message(o, io::show(v)));
      return v;
    }
    case OptionKind::real:
      return io::as_number(v, path);
    case OptionKind::flag:
    case OptionKind::toggle:
      if (!v.is_boolean()) throw io::InputError(path, "must be true or false, got " + io::show(v));
      return v;
    case OptionKind::text:
    case OptionKind::choice:
      if (!v.is_string()) throw io::InputError(path, "must be a string, got " + io::show(v));
      if (o.choices) {
        const auto& c = o.choices();
        if (std::find(c.begin(), c.end(), v.get<std::string>()) == c.end())
          throw io::InputError(path, "is not one of the codes, got " + io::show(v));
      }
      return v;
  }
  return v;
}
}  // namespace

Values values_from_json(const Command& c, const json& options, const std::string& path) {
  if (!options.is_object()) throw io::InputError(path, "must be an object, got " + io::show(options));
  std::vector<std::string> keys;
  for (const Option& o : c.options)
    if (shows(o.surface, Surface::cli)) keys.push_back(o.key);
  io::reject_unknown_keys(options, path, keys);
  Values out;
  for (const auto& [key, v] : options.items()) out.set(key, checked_value(*c.option(key), v, path + "." + key));
  return out;
}

io::Case read_case(const Request& r, const io::Needs& needs, bool solver) {
  io::Case c = in_source(r, [&] { return io::parse_case(r.doc, needs); });
  // the overrides name their option (--method), not the file
  if (solver) io::override_solver(c, r.values.text("method"), r.values.real("rel_tol"), r.values.real("abs_tol"));
  return c;
}

}  // namespace luding::app
