#include "warning_merge.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>

namespace luding::io {

namespace {

// A warning split into text pieces and the numbers between them: text[0] num[0] text[1] ...
struct Split {
  std::vector<std::string> text;
  std::vector<std::string> nums;
  std::string key;  // the texts joined by '#': equal keys merge
};

bool digit(char c) { return c >= '0' && c <= '9'; }

// A number starts at a digit (or '-' / '.' before one) that does not continue a word
// ("restart_3", "chi^2" and "m^3" stay text).
bool number_start(const std::string& s, std::size_t i) {
  const char c = s[i];
  const bool lead = digit(c) || ((c == '-' || c == '.') && i + 1 < s.size() && digit(s[i + 1]));
  if (!lead || i == 0) return lead;
  const char p = s[i - 1];
  return !(std::isalnum(static_cast<unsigned char>(p)) || p == '_' || p == '^' || p == '.' || p == '-');
}

// Text between double quotes (a pair's name, `pair "1-2"`; a JSON key) holds no numbers.
Split split(const std::string& s) {
  Split out;
  std::string piece;
  bool quoted = false;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == '"') quoted = !quoted;
    if (!quoted && number_start(s, i)) {
      char* end = nullptr;
      std::strtod(s.c_str() + i, &end);
      const std::size_t n = static_cast<std::size_t>(end - (s.c_str() + i));
      if (n > 0) {
        out.text.push_back(piece);
        out.key += piece + "#";
        piece.clear();
        out.nums.push_back(s.substr(i, n));
        i += n;
        continue;
      }
    }
    piece += s[i++];
  }
  out.text.push_back(piece);
  out.key += piece;
  return out;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool differs(const std::vector<Split>& g, std::size_t k) {
  for (const auto& s : g)
    if (s.nums[k] != g[0].nums[k]) return true;
  return false;
}

// The number that names the datum: a velocity ("v = ") or an index ("[") that differs, else the
// first number that differs.
std::size_t datum_position(const std::vector<Split>& g) {
  std::size_t first = g[0].nums.size();
  for (std::size_t k = 0; k < g[0].nums.size(); ++k) {
    if (!differs(g, k)) continue;
    if (ends_with(g[0].text[k], "v = ") || ends_with(g[0].text[k], "[")) return k;
    first = std::min(first, k);
  }
  return first;
}

std::string merged(const std::vector<Split>& g) {
  std::string out = g[0].text[0];
  const std::size_t listed = datum_position(g);
  for (std::size_t k = 0; k < g[0].nums.size(); ++k) {
    if (k == listed) {  // the datum: every value, in order
      for (std::size_t i = 0; i < g.size(); ++i) out += (i ? ", " : "") + g[i].nums[k];
    } else if (!differs(g, k)) {
      out += g[0].nums[k];
    } else {  // another quantity that differs: its range
      std::size_t lo = 0, hi = 0;
      for (std::size_t i = 1; i < g.size(); ++i) {
        const double x = std::strtod(g[i].nums[k].c_str(), nullptr);
        if (x < std::strtod(g[lo].nums[k].c_str(), nullptr)) lo = i;
        if (x > std::strtod(g[hi].nums[k].c_str(), nullptr)) hi = i;
      }
      out += g[lo].nums[k] + " to " + g[hi].nums[k];
    }
    out += g[0].text[k + 1];
  }
  return out;
}

}  // namespace

std::vector<std::string> merge_warnings(const std::vector<std::string>& w) {
  std::vector<std::vector<Split>> groups;
  std::map<std::string, std::size_t> index;
  for (const auto& s : w) {
    Split sp = split(s);
    auto [it, fresh] = index.emplace(sp.key, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(std::move(sp));
  }
  std::vector<std::string> out;
  for (const auto& g : groups) out.push_back(merged(g));  // a group of one is the warning itself
  return out;
}

}  // namespace luding::io
