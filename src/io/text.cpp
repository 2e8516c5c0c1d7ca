#include "text.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace luding::io {

using nlohmann::json;

std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size() || (n == 2 && c < 0xC2) || (n == 4 && c > 0xF4)) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) >> 6) != 0x2) return 0;
  const unsigned char c1 = b(i + 1 < s.size() ? i + 1 : i);
  if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 > 0x9F) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 > 0x8F))
    return 0;  // overlong, surrogate or beyond U+10FFFF (RFC 3629 table)
  return n;
}

namespace {
std::string escaped_control(unsigned char c) {
  switch (c) {
    case '\n': return "\\n";
    case '\t': return "\\t";
    case '\r': return "\\r";
    default: {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      return buf;
    }
  }
}
}  // namespace

std::string printable_message(const std::string& s) {
  std::string out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i < s.size() && s[i] != '\n' && s[i] != '\t') continue;
    out += printable(s.substr(start, i - start), 16384);
    if (i < s.size()) out += s[i];
    start = i + 1;
  }
  return out;
}

std::string printable(const std::string& s, std::size_t max_bytes) {
  // Every key of every parsed document passes here (io::join_path): printable ASCII within the
  // budget is its own printable form.
  if (s.size() <= max_bytes && std::all_of(s.begin(), s.end(), [](char ch) { return ch >= 0x20 && ch < 0x7F; }))
    return s;
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    std::string piece;
    if (n == 0) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      piece = buf;
    } else if (c < 0x20 || c == 0x7F) {
      piece = escaped_control(c);
    } else {
      piece = s.substr(i, n);
    }
    if (out.size() + piece.size() > max_bytes) return out + "...";
    out += piece;
    i += n == 0 ? 1 : n;
  }
  return out;
}

namespace {
// Appends the JSON text of v to out until `budget` bytes are used (the recursion is bounded by
// the budget: every level writes at least one byte).
class BoundedWriter {
 public:
  explicit BoundedWriter(std::size_t budget) : budget_(budget) {}
  bool full() const { return out_.size() >= budget_; }
  std::string take() { return out_.size() > budget_ ? cut(out_, budget_) : out_; }

  void write(const json& v) {
    if (full()) return;
    if (v.is_object()) return container(v, '{', '}', true);
    if (v.is_array()) return container(v, '[', ']', false);
    out_ += v.is_string() ? string_text(v.get_ref<const std::string&>()) : v.dump();
  }

 private:
  static std::string string_text(const std::string& s) {
    // nlohmann escapes control characters; a programmatic string may not be UTF-8 (dump would throw).
    return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
  }
  static std::string cut(const std::string& s, std::size_t max_bytes) {
    std::size_t i = 0;
    while (i < s.size()) {
      const std::size_t n = utf8_length(s, i);
      if (i + (n ? n : 1) > max_bytes - 3) break;
      i += n ? n : 1;
    }
    return s.substr(0, i) + "...";
  }
  void container(const json& v, char open, char close, bool keys) {
    out_ += open;
    bool first = true;
    for (auto it = v.begin(); it != v.end() && !full(); ++it) {
      if (!first) out_ += ',';
      first = false;
      if (keys) out_ += string_text(it.key()) + ":";
      write(it.value());
    }
    out_ += close;
  }
  std::size_t budget_;
  std::string out_;
};
}  // namespace

std::string show(const json& value, std::size_t max_bytes) {
  BoundedWriter w(max_bytes < 8 ? 8 : max_bytes);
  w.write(value);
  return w.take();
}

}  // namespace luding::io
