#include "number_format.hpp"

#include "shortest.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>

namespace luding::io {

namespace {
// nlohmann/detail/conversions/to_chars.hpp: kMinExp = -4, kMaxExp = digits10 of double = 15.
constexpr int kMinExp = -4;
constexpr int kMaxExp = 15;

char* exponent(char* out, int e) {
  *out++ = e < 0 ? '-' : '+';
  if (e < 0) e = -e;
  if (e >= 100) *out++ = char('0' + e / 100), e %= 100;
  *out++ = char('0' + e / 10);
  *out++ = char('0' + e % 10);
  return out;
}

// Copies of digit strings are done 17 bytes at a time (fixed size: no call, no length branch):
// a digit string is at most 17 long, its buffer (Digits) is padded, and every output buffer has
// kNumberChars, enough for the overrun; what is copied past the digits is overwritten or past
// the returned end.
void copy17(char* out, const char* from) { std::memcpy(out, from, 17); }

// digits[0..k) with the decimal point n places from their start (value = 0.digits × 10^n),
// laid out as nlohmann's format_buffer does.
char* layout(char* out, const char* digits, int k, int n) {
  if (k <= n && n <= kMaxExp) {  // digits[000].0
    copy17(out, digits);
    std::memset(out + k, '0', 16);  // n − k < 16
    out += n;
    *out++ = '.';
    *out++ = '0';
    return out;
  }
  if (0 < n && n <= kMaxExp) {  // dig.its
    copy17(out, digits);
    out[n] = '.';
    copy17(out + n + 1, digits + n);
    return out + k + 1;
  }
  if (kMinExp < n && n <= 0) {  // 0.[000]digits
    *out++ = '0';
    *out++ = '.';
    std::memset(out, '0', 4);  // −n < 4
    copy17(out - n, digits);
    return out - n + k;
  }
  *out++ = digits[0];  // d[.igits]e±XX
  if (k > 1) {
    *out++ = '.';
    copy17(out, digits + 1);
    out += k - 1;
  }
  *out++ = 'e';
  return exponent(out, n - 1);
}

// The shortest round-trip digits of a finite x > 0 (io/shortest.hpp) as text: x = 0.digits × 10^n.
struct Digits {
  char text[40] = {};  // the 17-digit field (leading zeros) in [0, 17), padding after it
  const char* digits;  // text + 17 − k
  int k;               // digit count
  int n;
};

// "00" ... "99".
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10[] = {1u,
                                    10u,
                                    100u,
                                    1000u,
                                    10000u,
                                    100000u,
                                    1000000u,
                                    10000000u,
                                    100000000u,
                                    1000000000u,
                                    10000000000u,
                                    100000000000u,
                                    1000000000000u,
                                    10000000000000u,
                                    100000000000000u,
                                    1000000000000000u,
                                    10000000000000000u,
                                    100000000000000000u,
                                    1000000000000000000u,
                                    10000000000000000000u};

// Decimal digits of m > 0: from its bit length (1233 / 2^12 ≈ log10 2), one correction.
int digit_count(std::uint64_t m) {
  const int guess = ((64 - __builtin_clzll(m)) * 1233) >> 12;
  return guess + (m >= kPow10[guess]);
}

// v < 1e8 as exactly 8 digits: four independent pairs (no loop-carried division).
void write8(char* p, std::uint32_t v) {
  const std::uint32_t a = v / 10000, b = v % 10000;
  std::memcpy(p, kPairs + 2 * (a / 100), 2);
  std::memcpy(p + 2, kPairs + 2 * (a % 100), 2);
  std::memcpy(p + 4, kPairs + 2 * (b / 100), 2);
  std::memcpy(p + 6, kPairs + 2 * (b % 100), 2);
}

void shortest(Digits& d, double x) {
  const Decimal dec = shortest_decimal(x);
  const std::uint64_t m = dec.significand;  // < 1e17
  d.k = digit_count(m);
  d.n = d.k + dec.exponent;
  const std::uint64_t top = m / 100000000;  // < 1e9
  const auto t = std::uint32_t(top);
  d.text[0] = char('0' + t / 100000000);
  write8(d.text + 1, t % 100000000);
  write8(d.text + 9, std::uint32_t(m - top * 100000000));
  d.digits = d.text + 17 - d.k;
}

// The %f text of 0.digits × 10^n (shortest_text_length chose it: n − k <= 6, −n <= 3):
// digits[000], dig.its or 0.[000]digits.
char* fixed(char* out, const char* digits, int k, int n) {
  if (n >= k) {
    copy17(out, digits);
    std::memset(out + k, '0', 8);
    return out + n;
  }
  if (n > 0) {
    copy17(out, digits);
    out[n] = '.';
    copy17(out + n + 1, digits + n);
    return out + k + 1;
  }
  *out++ = '0';
  *out++ = '.';
  std::memset(out, '0', 4);
  copy17(out - n, digits);
  return out - n + k;
}

// The %e text d[.ddd]e±XX (at least two exponent digits) of 0.digits × 10^n.
char* scientific(char* out, const char* digits, int k, int n) {
  *out++ = digits[0];
  if (k > 1) {
    *out++ = '.';
    copy17(out, digits + 1);
    out += k - 1;
  }
  *out++ = 'e';
  return exponent(out, n - 1);
}

int exponent_digits(int e) { return e <= -100 || e >= 100 ? 3 : 2; }
}  // namespace

char* json_number(char* out, double x) {
  if (!std::isfinite(x)) {
    std::memcpy(out, "null", 4);
    return out + 4;
  }
  if (std::signbit(x)) *out++ = '-', x = -x;
  if (x == 0.0) {
    std::memcpy(out, "0.0", 3);
    return out + 3;
  }
  Digits d;
  shortest(d, x);
  return layout(out, d.digits, d.k, d.n);
}

// std::to_chars(out, end, x) without a format picks the shorter of the %f and %e texts of the
// shortest digits, %f on a tie ([charconv.to.chars]); tests/io/test_output_format.cpp compares.
char* csv_number(char* out, double x) {
  if (!std::isfinite(x)) return std::to_chars(out, out + kNumberChars, x).ptr;
  if (std::signbit(x)) *out++ = '-', x = -x;
  if (x == 0.0) return *out = '0', out + 1;
  Digits d;
  shortest(d, x);
  const int k = d.k, n = d.n;
  const int fixed_length = n >= k ? n : n > 0 ? k + 1 : 2 - n + k;
  const int scientific_length = k + (k > 1) + 2 + exponent_digits(n - 1);
  if (fixed_length > scientific_length) return scientific(out, d.digits, k, n);
  // An integer of 2^53 or more in %f: libstdc++ prints its exact digits, not the shortest ones
  // padded with zeros (both read back as x); that rare case is left to it.
  if (n > k && x >= 0x1p53) return std::to_chars(out, out + kNumberChars, x).ptr;
  return fixed(out, d.digits, k, n);
}

char* integer_text(char* out, long x) { return std::to_chars(out, out + kNumberChars, x).ptr; }

std::string number_text(double x) {
  if (std::isnan(x)) return "nan";  // the sign of a NaN means nothing to a reader
  char buf[kNumberChars];
  return std::string(buf, csv_number(buf, x));
}

std::string short_number(double x) {
  if (!std::isfinite(x)) return number_text(x);
  if (std::fabs(x) < 1e6 && x == std::round(x)) return number_text(x);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace luding::io
