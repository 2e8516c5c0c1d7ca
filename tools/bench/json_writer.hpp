#pragma once
// A small streaming JSON writer for the benchmark outputs (the tool stays outside io/, so it does
// not pull nlohmann_json in). Non-finite numbers are written as null, like io/ does.
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace luding::bench {

class JsonWriter {
 public:
  // Containers nested deeper than inline_depth, and everything inside a compact container, are
  // written on one line.
  explicit JsonWriter(std::ostream& os, int inline_depth = 4) : os_(os), inline_depth_(inline_depth) {}
  void begin_object(bool compact = false) { open('{', compact); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  void key(const std::string& k) {
    separate();
    string(k);
    os_ << ": ";
    after_key_ = true;
  }
  void value(double v) {
    separate();
    if (!std::isfinite(v)) {
      os_ << "null";
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    os_ << buf;
  }
  void value(long v) { separate(), os_ << v; }
  void value(int v) { value(static_cast<long>(v)); }
  void value(bool v) { separate(), os_ << (v ? "true" : "false"); }
  void value(const std::string& v) { separate(), string(v); }
  void value(const char* v) { value(std::string(v)); }
  void null() { separate(), os_ << "null"; }
  template <class T>
  void field(const std::string& k, const T& v) {
    key(k);
    value(v);
  }

 private:
  void open(char c, bool compact = false) {
    separate();
    os_ << c;
    first_.push_back(true);
    if (compact && compact_from_ == 0) compact_from_ = depth();
  }
  void close(char c) {
    const bool empty = first_.back();
    const bool broken = expanded();
    if (compact_from_ == depth()) compact_from_ = 0;
    first_.pop_back();
    if (!empty && broken) newline();
    os_ << c;
    if (first_.empty()) os_ << '\n';
  }
  void separate() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (first_.empty()) return;
    if (!first_.back()) os_ << (expanded() ? "," : ", ");
    first_.back() = false;
    if (expanded()) newline();
  }
  bool expanded() const { return depth() <= inline_depth_ && compact_from_ == 0; }
  void newline() {
    os_ << '\n';
    for (int i = 0; i < depth(); ++i) os_ << "  ";
  }
  int depth() const { return static_cast<int>(first_.size()); }
  void string(const std::string& s) {
    os_ << '"';
    for (char ch : s) {
      if (ch == '"' || ch == '\\')
        os_ << '\\' << ch;
      else if (ch == '\n')
        os_ << "\\n";
      else if (static_cast<unsigned char>(ch) < 0x20)
        os_ << ' ';
      else
        os_ << ch;
    }
    os_ << '"';
  }

  std::ostream& os_;
  int inline_depth_;
  std::vector<bool> first_;
  bool after_key_ = false;
  int compact_from_ = 0;  // depth of the outermost open compact container (0: none)
};

}  // namespace luding::bench
