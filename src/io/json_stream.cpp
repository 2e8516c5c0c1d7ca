#include "json_stream.hpp"

#include "number_format.hpp"

namespace luding::io {

void JsonStream::indent(int level) {
  static const std::string spaces(256, ' ');
  for (std::size_t n = 2 * std::size_t(level); n > 0;) {
    const std::size_t m = std::min(n, spaces.size());
    out_.append(spaces, 0, m);
    n -= m;
  }
}

void JsonStream::element() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (empty_.empty()) return;  // the top value
  out_ += empty_.back() ? "\n" : ",\n";
  empty_.back() = false;
  indent(depth_ + int(empty_.size()));
}

JsonStream& JsonStream::open(char bracket) {
  element();
  out_ += bracket;
  empty_.push_back(true);
  return *this;
}

JsonStream& JsonStream::close(char bracket) {
  const bool empty = empty_.back();
  empty_.pop_back();
  if (!empty) {
    out_ += '\n';
    indent(depth_ + int(empty_.size()));
  }
  out_ += bracket;
  return *this;
}

JsonStream& JsonStream::key(std::string_view k) {
  element();
  append_json_string(out_, k);
  out_ += ": ";
  after_key_ = true;
  return *this;
}

JsonStream& JsonStream::number(double x) {
  element();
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
    indent(depth_ + int(empty_.size()));
  }
  out_.append(text, from, std::string::npos);
  return *this;
}

void append_json_string(std::string& out, std::string_view s) {
  static const char* hex = "0123456789abcdef";
  out += '"';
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
