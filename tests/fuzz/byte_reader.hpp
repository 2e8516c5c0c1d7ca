#pragma once
// Turns fuzzer bytes into bounded numbers (a gcc-buildable stand-in for libFuzzer's
// FuzzedDataProvider, so the replay driver and the fuzz targets share one decoder).
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace luding::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  // Two bytes → [0, 1], both ends reachable.
  double unit() {
    const unsigned hi = byte(), lo = byte();
    return double(hi << 8 | lo) / 65535.0;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // lo · (hi/lo)^u: every decade of [lo, hi] equally likely (lo > 0).
  double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, unit()); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace luding::fuzz
