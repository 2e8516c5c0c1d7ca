// Synthetic data generation (src/fit/synth.hpp): deterministic, standard normal, noise switch.
#include <catch2/catch.hpp>
#include <cmath>

#include "fit/synth.hpp"

using namespace luding::fit;

TEST_CASE("normal stream is deterministic and standard", "[synth]") {
  NormalStream a(42), b(42), c(43);
  double sum = 0, sum2 = 0;
  bool same = true, differs = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = a.next();
    same &= x == b.next();
    differs |= x != c.next();
    sum += x;
    sum2 += x * x;
  }
  CHECK(same);
  CHECK(differs);
  // Sample mean ~ N(0, 1/n): |mean| < 4/√n; sample variance within 4·√(2/n) of 1.
  CHECK(std::fabs(sum / n) < 4.0 / std::sqrt(n));
  CHECK(std::fabs(sum2 / n - 1.0) < 4.0 * std::sqrt(2.0 / n));
}

TEST_CASE("noise off or an exactly observed datum keeps the exact value, and the stream in step", "[synth]") {
  NormalStream a(7), b(7);
  CHECK(synthetic_value(0.5, 0.01, false, false, a) == 0.5);
  CHECK(synthetic_value(0.0, 0.01, true, true, a) == 0.0);
  b.next();
  b.next();
  const double z = b.next();
  CHECK(synthetic_value(0.5, 0.01, true, false, a) == 0.5 + 0.01 * z);
}
