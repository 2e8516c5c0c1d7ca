#include "json_stream.hpp"

#include "number_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace luding::io {

namespace {
// ",\n" and the indentation of up to 40 levels, appended in one piece.
constexpr std::string_view kBreak =
    ",\n                                                                                ";
}  // namespace

void JsonStream::indent(int level) { out_.append(2 * std::size_t(level), ' '); }

void JsonStream::element() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (open_ == 0) return;  // the top value
  const std::size_t spaces = 2 * std::size_t(depth_ + open_);
  const std::size_t skip = count_[open_ - 1]++ == 0 ? 1 : 0;  // no comma before the first element
  if (spaces + 2 > kBreak.size()) {
    out_ += kBreak.substr(skip, 2 - skip);
    return indent(depth_ + open_);
  }
  out_.append(kBreak.data() + skip, spaces + 2 - skip);
}

JsonStream& JsonStream::open(char bracket) {
  element();
  out_ += bracket;
  if (open_ == kMaxOpen) throw std::logic_error("JsonStream: more than 32 levels open");
  count_[open_] = 0;
  key_[open_] = {};
  array_[open_++] = bracket == '[';
  return *this;
}

JsonStream& JsonStream::close(char bracket) {
  if (count_[--open_] != 0) {
    out_ += '\n';
    indent(depth_ + open_);
  }
  out_ += bracket;
  return *this;
}

JsonStream& JsonStream::key(std::string_view k) {
  element();
  if (open_ > 0) key_[open_ - 1] = k;
  char buf[64];
  const auto plain = [](char c) { return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20; };
  // "key": in one append when there is nothing to escape (identifiers); any other key (a NUL, a
  // quote) is escaped in full, never cut or written raw (issue 21).
  if (k.size() + 4 <= sizeof buf && std::all_of(k.begin(), k.end(), plain)) {
    buf[0] = '"';
    std::memcpy(buf + 1, k.data(), k.size());
    std::memcpy(buf + 1 + k.size(), "\": ", 3);
    out_.append(buf, k.size() + 4);
  } else {
    append_json_string(out_, k);
    out_ += ": ";
  }
  after_key_ = true;
  return *this;
}

char* JsonStream::member_prefix(char* buf, std::string_view k) {
  const std::size_t spaces = 2 * std::size_t(depth_ + open_);
  if (after_key_ || open_ == 0 || k.size() > 60 || spaces + 2 > kBreak.size()) return nullptr;
  const std::size_t skip = count_[open_ - 1]++ == 0 ? 1 : 0;
  key_[open_ - 1] = k;
  if (spaces + 2 <= 16)
    std::memcpy(buf, kBreak.data() + skip, 16);  // fixed size: no call
  else
    std::memcpy(buf, kBreak.data() + skip, spaces + 2 - skip);
  char* p = buf + spaces + 2 - skip;
  *p++ = '"';
  std::memcpy(p, k.data(), k.size());
  std::memcpy(p + k.size(), "\": ", 3);
  return p + k.size() + 3;
}

JsonStream& JsonStream::member(std::string_view k, double x) {
  char buf[kBreak.size() + 64 + kNumberChars];
  char* p = member_prefix(buf, k);
  if (!p) return key(k).number(x);
  if (!std::isfinite(x)) non_finite();
  out_.append(buf, json_number(p, x));
  return *this;
}

JsonStream& JsonStream::member(std::string_view k, bool b) {
  char buf[kBreak.size() + 64 + 8];
  char* p = member_prefix(buf, k);
  if (!p) return key(k).boolean(b);
  if (b)
    std::memcpy(p, "true", 4), p += 4;
  else
    std::memcpy(p, "false", 5), p += 5;
  out_.append(buf, p);
  return *this;
}

// Names (method, branch, kind) are plain identifiers: one append; anything else is escaped.
JsonStream& JsonStream::member(std::string_view k, const char* s) {
  char buf[kBreak.size() + 64 + 40];
  const std::size_t n = std::strlen(s);
  const bool plain = n <= 32 && std::all_of(s, s + n, [](char c) {
                       return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20;
                     });
  char* p = plain ? member_prefix(buf, k) : nullptr;
  if (!p) return key(k).string(s);
  *p++ = '"';
  std::memcpy(p, s, n);
  p[n] = '"';
  out_.append(buf, p + n + 1);
  return *this;
}

JsonStream& JsonStream::member_or_null(std::string_view k, double x) {
  if (std::isfinite(x)) return member(k, x);
  return key(k).null();
}

void JsonStream::non_finite() const {
  std::string path;
  for (int i = 0; i < open_; ++i) {
    if (array_[i]) {
      path += '[' + std::to_string(count_[i] - 1) + ']';
    } else {
      if (!path.empty()) path += '.';
      path += key_[i];
    }
  }
  throw NonFiniteNumber(path.empty() ? "(top level)" : path);
}

JsonStream& JsonStream::member(std::string_view k, long x) {
  char buf[kBreak.size() + 64 + kNumberChars];
  char* p = member_prefix(buf, k);
  if (!p) return key(k).integer(x);
  out_.append(buf, integer_text(p, x));
  return *this;
}

JsonStream& JsonStream::number(double x) {
  element();
  if (!std::isfinite(x)) non_finite();
  char buf[kNumberChars];
  out_.append(buf, json_number(buf, x));
  return *this;
}

JsonStream& JsonStream::integer(long x) {
  element();
  char buf[kNumberChars];
  out_.append(buf, integer_text(buf, x));
  return *this;
}

JsonStream& JsonStream::boolean(bool b) {
  element();
  out_ += b ? "true" : "false";
  return *this;
}

JsonStream& JsonStream::null() {
  element();
  out_ += "null";
  return *this;
}

JsonStream& JsonStream::string(std::string_view s) {
  element();
  append_json_string(out_, s);
  return *this;
}

// JSON strings cannot hold a raw newline, so every newline of the dump starts a line to indent.
JsonStream& JsonStream::value(const nlohmann::json& v) {
  element();
  const std::string text = v.dump(2);
  std::size_t from = 0;
  for (std::size_t nl; (nl = text.find('\n', from)) != std::string::npos; from = nl + 1) {
    out_.append(text, from, nl + 1 - from);
    indent(depth_ + open_);
  }
  out_.append(text, from, std::string::npos);
  return *this;
}

void append_json_string(std::string& out, std::string_view s) {
  static const char* hex = "0123456789abcdef";
  const auto plain = [](char c) { return c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20; };
  out += '"';
  if (std::all_of(s.begin(), s.end(), plain)) {  // keys and names: one append
    out.append(s);
    out += '"';
    return;
  }
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += "\\u00";
          out += hex[(c >> 4) & 0xf];
          out += hex[c & 0xf];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace luding::io
