#include "shortest.hpp"

#include <cstring>

namespace luding::io {

namespace {
__extension__ typedef unsigned __int128 Wide;  // GCC and Clang on 64-bit targets

struct U128 {
  std::uint64_t hi, lo;
};
constexpr U128 kPow10[] = {
#include "pow10_table.inc"
};
constexpr int kMinK = -292;  // first entry of the table

// floor(log10 2^e) and, with the lower boundary closer, floor(log10 (3/4) 2^e) (sec. 9, the
// constants 1262611 / 2^22 ≈ log10 2 and 524031 / 2^22 ≈ −log10 3/4, exact for |e| <= 1650).
int floor_log10_pow2(int e, bool three_quarters) { return (e * 1262611 - (three_quarters ? 524031 : 0)) >> 22; }
// floor(log2 10^e) (1741647 / 2^19 ≈ log2 10, exact for |e| <= 1233).
int floor_log2_pow10(int e) { return (e * 1741647) >> 19; }

// g·cp / 2^128 rounded to odd (sec. 9, rop): the high word, its last bit set when a fraction is
// left (the low 64 bits of the product are below g's error and ignored, hence z > 1).
std::uint64_t round_to_odd(U128 g, std::uint64_t cp) {
  const Wide x = Wide(g.lo) * cp;
  const Wide y = Wide(g.hi) * cp;
  const std::uint64_t x1 = std::uint64_t(x >> 64), y0 = std::uint64_t(y), y1 = std::uint64_t(y >> 64);
  const std::uint64_t z = y0 + x1;
  const std::uint64_t vb = y1 + (z < y0);
  return vb | (z > 1);
}

Decimal strip_zeros(std::uint64_t s, int k) {
  while (s != 0 && s % 10 == 0) s /= 10, ++k;
  return {s, k};
}
}  // namespace

Decimal shortest_decimal(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint64_t fraction = bits & ((std::uint64_t(1) << 52) - 1);
  const int biased = int(bits >> 52) & 0x7ff;
  std::uint64_t c;
  int q;
  if (biased != 0) {
    c = fraction | (std::uint64_t(1) << 52);
    q = biased - 1075;
    if (q <= 0 && q > -53 && (c & ((std::uint64_t(1) << -q) - 1)) == 0) return strip_zeros(c >> -q, 0);  // an integer
  } else {
    c = fraction;
    q = -1074;
  }
  // The rounding interval [cbl, cbr] · 2^(q−2) around x = cb · 2^(q−2); its ends belong to it
  // when c is even (round half to even reads them back as x).
  const bool even = (c & 1) == 0;
  const bool closer_below = fraction == 0 && biased > 1;
  const std::uint64_t cb = 4 * c, cbl = cb - 2 + closer_below, cbr = cb + 2;
  const int k = floor_log10_pow2(q, closer_below);
  const int h = q + floor_log2_pow10(-k) + 1;  // 1 ... 4
  const U128 g = kPow10[-k - kMinK];
  const std::uint64_t vb = round_to_odd(g, cb << h), vbl = round_to_odd(g, cbl << h), vbr = round_to_odd(g, cbr << h);
  const std::uint64_t lower = vbl + !even, upper = vbr - !even;
  // Candidates (sec. 8, fig. 4): one digit fewer (s', a multiple of 10^(k+1)), else s or s + 1.
  const std::uint64_t s = vb / 4;
  if (s >= 10) {
    const std::uint64_t sp = s / 10;
    const bool up_in = lower <= 40 * sp, wp_in = 40 * sp + 40 <= upper;
    if (up_in != wp_in) return strip_zeros(sp + wp_in, k + 1);
  }
  const bool u_in = lower <= 4 * s, w_in = 4 * s + 4 <= upper;
  if (u_in != w_in) return strip_zeros(s + w_in, k);
  const std::uint64_t mid = 4 * s + 2;  // both in: the nearer, ties to even
  return strip_zeros(s + (vb > mid || (vb == mid && (s & 1) != 0)), k);
}

}  // namespace luding::io
