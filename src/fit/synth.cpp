#include "synth.hpp"

#include <cmath>

namespace luding::fit {

double NormalStream::next() {
  const double u1 = (static_cast<double>(g_() >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
  const double u2 = (static_cast<double>(g_() >> 11) + 0.5) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double synthetic_value(double exact, double sigma, bool noise, bool observed_exactly, NormalStream& n) {
  const double z = n.next();
  return noise && !observed_exactly ? exact + sigma * z : exact;
}

}  // namespace luding::fit
