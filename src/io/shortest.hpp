#pragma once
// The shortest decimal that reads back as a given double, nearest to it (ties to even): the digits
// std::to_chars prints, found by Giulietti's Schubfach algorithm (2020, "The Schubfach way to
// render doubles"), in less than half the time of libstdc++'s Ryu path. io/number_format.cpp lays
// the digits out; tests/io/test_output_format.cpp compares them with std::to_chars.
#include <cstdint>

namespace luding::io {

struct Decimal {
  std::uint64_t significand;  // at most 17 digits, no trailing zero
  int exponent;               // x = significand × 10^exponent
};

// x finite and > 0.
Decimal shortest_decimal(double x);

}  // namespace luding::io
