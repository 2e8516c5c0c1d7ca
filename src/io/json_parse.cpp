// parse_json / read_json_bounded / check_depth (json_read.hpp): the input limits of limits.hpp,
// enforced while parsing. nlohmann's parser itself is iterative; what recursed without bound was
// dump() and the destructor-free echo of a 1e5-deep value, so depth is refused here, at the edge.
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "error.hpp"
#include "json_read.hpp"
#include "limits.hpp"

namespace luding::io {

namespace {

// One open object or array of the parse: its path, the keys seen, the next array index.
struct Frame {
  std::string path;
  bool object = false;
  std::set<std::string> keys;
  std::string key;        // the object's current key
  std::size_t index = 0;  // the array's next element
};

class Guard {
 public:
  explicit Guard(std::string source) : source_(std::move(source)) {}

  bool operator()(int, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (event == E::object_start || event == E::array_start) return open(event == E::object_start);
    if (event == E::key) return key(parsed.get<std::string>());
    if (event == E::object_end || event == E::array_end) stack_.pop_back();
    if (++values_ > limits::kMaxValues)
      throw InputError(here(), "more than " + std::to_string(limits::kMaxValues) + " JSON values in " + source_ +
                                   " (limit of the input size, docs/cli.md \"Limits\")");
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }

 private:
  std::string here() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    return f.object ? join_path(f.path, f.key) : join_path(f.path, f.index);
  }
  bool open(bool object) {
    if (stack_.size() >= static_cast<std::size_t>(limits::kMaxDepth))
      throw InputError(here(), "nesting deeper than " + std::to_string(limits::kMaxDepth) + " levels in " + source_ +
                                   " (docs/cli.md \"Limits\")");
    Frame f;
    f.path = stack_.empty() ? std::string() : here();
    f.object = object;
    stack_.push_back(std::move(f));
    return true;
  }
  bool key(const std::string& k) {
    Frame& f = stack_.back();
    f.key = k;
    if (!f.keys.insert(k).second)
      throw InputError(join_path(f.path, k),
                       "duplicate key in one object (JSON would keep only the last value; "
                       "give it once)");
    return true;
  }
  std::string source_;
  std::vector<Frame> stack_;
  std::size_t values_ = 0;
};

}  // namespace

json parse_json(const std::string& text, const std::string& source) {
  if (text.size() > limits::kMaxInputBytes)
    throw InputError("", source + ": larger than " + std::to_string(limits::kMaxInputBytes) +
                             " bytes (input size limit, docs/cli.md \"Limits\")");
  try {
    Guard guard(source);
    return json::parse(text, [&guard](int d, json::parse_event_t e, json& v) { return guard(d, e, v); });
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError("", source + ": invalid JSON: " + printable(e.what(), 300));
  }
}

json read_json_bounded(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("", "cannot read " + printable(file));
  std::string text;
  std::vector<char> chunk(1 << 16);
  while (in && text.size() <= limits::kMaxInputBytes) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw InputError("", "cannot read " + printable(file) + " (read error; a directory?)");
  return parse_json(text, printable(file));
}

void check_depth(const json& value, const std::string& path) {
  // Iterative walk (an explicit stack), so the check itself cannot overflow the call stack. The
  // path named is the first container too deep, as parse_json names it for a file.
  const std::string root = path == "(top level)" ? std::string() : path;
  std::vector<std::tuple<const json*, int, std::string>> todo{{&value, 1, root}};
  while (!todo.empty()) {
    auto [v, depth, at] = std::move(todo.back());
    todo.pop_back();
    if (!v->is_structured()) continue;
    if (depth > limits::kMaxDepth)
      throw InputError(at.empty() ? path : at,
                       "nesting deeper than " + std::to_string(limits::kMaxDepth) + " levels (docs/cli.md \"Limits\")");
    if (v->is_object())
      for (auto it = v->begin(); it != v->end(); ++it)
        todo.emplace_back(&it.value(), depth + 1, join_path(at, it.key()));
    else
      for (std::size_t i = 0; i < v->size(); ++i) todo.emplace_back(&(*v)[i], depth + 1, join_path(at, i));
  }
}

void check_finite(const json& result) {
  std::vector<std::pair<const json*, std::string>> todo{{&result, ""}};
  while (!todo.empty()) {
    auto [v, path] = todo.back();
    todo.pop_back();
    if (v->is_number_float() && !std::isfinite(v->get<double>()))
      throw std::logic_error("internal error: the result holds a non-finite number at " +
                             (path.empty() ? std::string("(top level)") : path) + "; nothing was written");
    if (v->is_object())
      for (auto it = v->begin(); it != v->end(); ++it) todo.emplace_back(&it.value(), join_path(path, it.key()));
    else if (v->is_array())
      for (std::size_t i = 0; i < v->size(); ++i) todo.emplace_back(&(*v)[i], join_path(path, i));
  }
}

std::string result_text(const json& result) {
  check_finite(result);
  return result.dump(2) + "\n";
}

}  // namespace luding::io
