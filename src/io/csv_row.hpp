#pragma once
// Rows of the CSV outputs built in one piece (collide's trajectory, the dem sweep): numbers as the
// shortest text that reads back to the same double (io::csv_number, as the streamed sweep and
// curve CSVs), cells separated by commas.
#include <string>
#include <string_view>

#include "number_format.hpp"

namespace luding::io {

class CsvRow {
 public:
  explicit CsvRow(std::string& out) : out_(out) {}
  CsvRow& operator<<(double x) {
    char b[kNumberChars];
    separate();
    out_.append(b, csv_number(b, x));
    return *this;
  }
  CsvRow& operator<<(std::string_view text) {
    separate();
    out_ += text;
    return *this;
  }
  // Ends the row; the next cell starts a new one.
  void end() { out_ += '\n', first_ = true; }

 private:
  void separate() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  std::string& out_;
  bool first_ = true;
};

}  // namespace luding::io
