#include "number_format.hpp"

#include "shortest.hpp"

#include <charconv>
#include <cstdint>
#include <cmath>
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

// digits[0..k) with the decimal point n places from their start (value = 0.digits × 10^n),
// laid out as nlohmann's format_buffer does.
char* layout(char* out, const char* digits, int k, int n) {
  if (k <= n && n <= kMaxExp) {  // digits[000].0
    std::memcpy(out, digits, std::size_t(k));
    std::memset(out + k, '0', std::size_t(n - k));
    out += n;
    *out++ = '.';
    *out++ = '0';
    return out;
  }
  if (0 < n && n <= kMaxExp) {  // dig.its
    std::memcpy(out, digits, std::size_t(n));
    out[n] = '.';
    std::memcpy(out + n + 1, digits + n, std::size_t(k - n));
    return out + k + 1;
  }
  if (kMinExp < n && n <= 0) {  // 0.[000]digits
    *out++ = '0';
    *out++ = '.';
    std::memset(out, '0', std::size_t(-n));
    std::memcpy(out - n, digits, std::size_t(k));
    return out - n + k;
  }
  *out++ = digits[0];  // d[.igits]e±XX
  if (k > 1) {
    *out++ = '.';
    std::memcpy(out, digits + 1, std::size_t(k - 1));
    out += k - 1;
  }
  *out++ = 'e';
  return exponent(out, n - 1);
}
}  // namespace

namespace {
// The shortest round-trip digits of a finite x > 0 (io/shortest.hpp) as text: x = 0.digits × 10^n.
struct Digits {
  char text[24];
  int k;  // digit count
  int n;
};

// "00" ... "99".
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPow10[] = {1u, 10u, 100u, 1000u, 10000u, 100000u, 1000000u, 10000000u, 100000000u,
                                    1000000000u, 10000000000u, 100000000000u, 1000000000000u, 10000000000000u,
                                    100000000000000u, 1000000000000000u, 10000000000000000u,
                                    100000000000000000u, 1000000000000000000u, 10000000000000000000u};

// Decimal digits of m > 0: from its bit length (1233 / 2^12 ≈ log10 2), one correction.
int digit_count(std::uint64_t m) {
  const int guess = ((64 - __builtin_clzll(m)) * 1233) >> 12;
  return guess + (m >= kPow10[guess]);
}

// The significand's decimal digits, written in place two at a time from the right (32-bit
// arithmetic once the rest fits).
void shortest(Digits& d, double x) {
  const Decimal dec = shortest_decimal(x);
  std::uint64_t m = dec.significand;
  d.k = digit_count(m);
  d.n = d.k + dec.exponent;
  char* p = d.text + d.k;
  for (; m > 0xffffffffu; m /= 100) p -= 2, std::memcpy(p, kPairs + 2 * (m % 100), 2);
  auto r = std::uint32_t(m);
  for (; r >= 100; r /= 100) p -= 2, std::memcpy(p, kPairs + 2 * (r % 100), 2);
  if (r >= 10) std::memcpy(p - 2, kPairs + 2 * r, 2);
  else p[-1] = char('0' + r);
}

// The %f text of 0.digits × 10^n: digits[000], dig.its or 0.[000]digits.
char* fixed(char* out, const char* digits, int k, int n) {
  if (n >= k) {
    std::memcpy(out, digits, std::size_t(k));
    std::memset(out + k, '0', std::size_t(n - k));
    return out + n;
  }
  if (n > 0) {
    std::memcpy(out, digits, std::size_t(n));
    out[n] = '.';
    std::memcpy(out + n + 1, digits + n, std::size_t(k - n));
    return out + k + 1;
  }
  *out++ = '0';
  *out++ = '.';
  std::memset(out, '0', std::size_t(-n));
  std::memcpy(out - n, digits, std::size_t(k));
  return out - n + k;
}

// The %e text d[.ddd]e±XX (at least two exponent digits) of 0.digits × 10^n.
char* scientific(char* out, const char* digits, int k, int n) {
  *out++ = digits[0];
  if (k > 1) {
    *out++ = '.';
    std::memcpy(out, digits + 1, std::size_t(k - 1));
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
  return layout(out, d.text, d.k, d.n);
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
  if (fixed_length > scientific_length) return scientific(out, d.text, k, n);
  // An integer of 2^53 or more in %f: libstdc++ prints its exact digits, not the shortest ones
  // padded with zeros (both read back as x); that rare case is left to it.
  if (n > k && x >= 0x1p53) return std::to_chars(out, out + kNumberChars, x).ptr;
  return fixed(out, d.text, k, n);
}

char* integer_text(char* out, long x) { return std::to_chars(out, out + kNumberChars, x).ptr; }

}  // namespace luding::io
