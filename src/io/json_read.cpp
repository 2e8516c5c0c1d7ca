#include "json_read.hpp"

#include <algorithm>
#include <cmath>

#include "error.hpp"

namespace luding::io {

std::string join_path(const std::string& parent, const std::string& key) {
  const std::string k = printable(key, 80);  // a key may hold \u0000, newlines or 1 MB of text
  return parent.empty() ? k : parent + "." + k;
}
std::string join_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string closest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  if (word.size() > 64) return best;  // no hint for a huge key: the distance is O(size x candidates)
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 2) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best = c, best_d = d;
  }
  return best;
}

void reject_unknown_keys(const json& object, const std::string& path, const std::vector<std::string>& known) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    std::string hint = closest(it.key(), known);
    if (hint.empty() && it.key().size() >= 4)  // a shortened key: the keys it begins ("preload")
      for (const auto& k : known)
        if (k.size() > it.key().size() && k.compare(0, it.key().size(), it.key()) == 0)
          hint += (hint.empty() ? "" : "\" or \"") + k;
    throw InputError(join_path(path, it.key()),
                     "unknown key" + (hint.empty() ? std::string() : " (did you mean \"" + hint + "\"?)"));
  }
}

void expect_object(const json& value, const std::string& path) {
  if (!value.is_object()) throw InputError(path, "must be an object, got " + show(value));
}

const json& require_string(const json& parent, const std::string& key, const std::string& path) {
  const std::string p = join_path(path, key);
  if (!parent.is_object() || !parent.contains(key)) throw InputError(p, "missing (required here)");
  if (!parent.at(key).is_string()) throw InputError(p, "must be a string, got " + show(parent.at(key)));
  return parent.at(key);
}

const json& require_object(const json& parent, const std::string& key, const std::string& path) {
  const std::string p = join_path(path, key);
  if (!parent.contains(key)) throw InputError(p, "missing (required here)");
  expect_object(parent.at(key), p);
  return parent.at(key);
}

double as_number(const json& value, const std::string& path) {
  if (!value.is_number()) throw InputError(path, "must be a number, got " + show(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(path, "must be finite, got " + show(value));
  return x;
}

std::optional<double> optional_number(const json& object, const std::string& key, const std::string& path) {
  if (!object.contains(key)) return std::nullopt;
  return as_number(object.at(key), join_path(path, key));
}

std::optional<std::string> optional_choice(const json& object, const std::string& key, const std::string& path,
                                           std::initializer_list<const char*> choices) {
  if (!object.contains(key)) return std::nullopt;
  const json& v = object.at(key);
  std::string list;
  for (const char* c : choices) {
    if (v.is_string() && v.get<std::string>() == c) return std::string(c);
    list += std::string(list.empty() ? "" : ", ") + "\"" + c + "\"";
  }
  throw InputError(join_path(path, key), "must be one of " + list + ", got " + show(v));
}

std::optional<bool> optional_switch(const json& object, const std::string& key, const std::string& path) {
  if (!object.contains(key)) return std::nullopt;
  const json& v = object.at(key);
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_string() && v.get<std::string>() == "on") return true;
  if (v.is_string() && v.get<std::string>() == "off") return false;
  throw InputError(join_path(path, key), "must be \"on\" or \"off\", got " + show(v));
}

}  // namespace luding::io
