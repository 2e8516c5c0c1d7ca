#include "number_format.hpp"

#include <charconv>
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
  // Shortest scientific form d[.ddd]e±X: its digits (the point removed) and exponent feed the layout.
  char sci[kNumberChars];
  char* const end = std::to_chars(sci, sci + sizeof sci, x, std::chars_format::scientific).ptr;
  const char* digits = sci;
  char* e = sci + 1;
  if (*e == '.') {  // "d.ddd": move the first digit onto the point, the digits then start at sci + 1
    sci[1] = sci[0];
    digits = sci + 1;
    while (*++e != 'e') {
    }
  }
  int exp = 0;
  for (const char* p = e + 2; p != end; ++p) exp = 10 * exp + (*p - '0');
  if (e[1] == '-') exp = -exp;
  return layout(out, digits, int(e - digits), exp + 1);
}

char* csv_number(char* out, double x) { return std::to_chars(out, out + kNumberChars, x).ptr; }

char* integer_text(char* out, long x) { return std::to_chars(out, out + kNumberChars, x).ptr; }

}  // namespace luding::io
