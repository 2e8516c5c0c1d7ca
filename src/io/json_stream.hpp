#pragma once
// Pretty-printed JSON appended to a string as it is produced, in the layout of nlohmann's
// dump(2) (two spaces per level, "key": value, empty containers as {} and []), so a result can
// be written without building its DOM. Keys are written in the order given: callers give them
// sorted, as nlohmann's std::map-backed objects are, to keep the documents identical.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

namespace luding::io {

// A NaN or an infinity given to number() or member(k, double): a result never holds one where a
// number belongs (docs/cli.md). what() is its path inside this stream ("energy.viscous",
// "events[3].t"); the writer that owns the stream adds where the stream sits and gives up.
struct NonFiniteNumber : std::logic_error {
  using std::logic_error::logic_error;
};

class JsonStream {
 public:
  // Appends to out; the first value is written at nesting level `depth` (its members one deeper).
  explicit JsonStream(std::string& out, int depth = 0) : out_(out), depth_(depth) {}

  JsonStream& begin_object() { return open('{'); }
  JsonStream& end_object() { return close('}'); }
  JsonStream& begin_array() { return open('['); }
  JsonStream& end_array() { return close(']'); }
  JsonStream& key(std::string_view k);  // an identifier: escaped only when longer than 60 bytes

  JsonStream& number(double x);  // throws NonFiniteNumber when x is not finite
  JsonStream& integer(long x);
  JsonStream& boolean(bool b);
  JsonStream& null();
  JsonStream& string(std::string_view s);
  JsonStream& value(const nlohmann::json& v);  // a small block (configuration echo): dumped, re-indented

  // One member, "key": value: with the separator, in one append (the streamed results are
  // mostly these).
  JsonStream& member(std::string_view k, double x);
  // A field documented as nullable (docs/cli.md: contact_time of a capture, restitution_tangential
  // of a head-on impact): null when x is not finite, as io::number_or_null.
  JsonStream& member_or_null(std::string_view k, double x);
  JsonStream& member(std::string_view k, long x);
  JsonStream& member(std::string_view k, bool b);
  JsonStream& member(std::string_view k, const char* s);

 private:
  JsonStream& open(char bracket);
  JsonStream& close(char bracket);
  void element();  // separator and indentation before an array element or an object key
  void indent(int level);
  // Writes separator, indentation and "k": into buf; nullptr when k or the depth is too large.
  char* member_prefix(char* buf, std::string_view k);
  [[noreturn]] void non_finite() const;  // throws NonFiniteNumber with the current path

  static constexpr int kMaxOpen = 32;  // results nest 4 deep; echoed blocks go through value()

  std::string& out_;
  int depth_;
  int open_ = 0;  // containers open in this stream
  // Per open container: elements written so far (0: empty; an array's last index is count − 1),
  // whether it is an array, and the last key written in it (the path of a non-finite number).
  std::size_t count_[kMaxOpen] = {};
  bool array_[kMaxOpen] = {};
  std::string_view key_[kMaxOpen];
  bool after_key_ = false;
};

// Appends the JSON string literal of s (quotes, backslash and control characters escaped as
// nlohmann does; other bytes as they are).
void append_json_string(std::string& out, std::string_view s);

}  // namespace luding::io
