#pragma once
// Synthetic data (docs/fit.md "Worked examples"): model values at known parameters plus seeded
// Gaussian noise. Box–Muller on mt19937_64, so the numbers are the same with every standard
// library (std::normal_distribution is implementation-defined).
#include <random>

namespace luding::fit {

class NormalStream {
 public:
  explicit NormalStream(unsigned long long seed) : g_(seed) {}
  double next();  // N(0, 1)

 private:
  std::mt19937_64 g_;
};

// exact + σ N(0,1), or exact without noise; a restitution of exactly 0 (the pair sticks) is
// observed as sticking, without noise. One normal is drawn per datum either way, so turning
// noise off or a datum sticking does not shift the others' noise.
double synthetic_value(double exact, double sigma, bool noise, bool observed_exactly, NormalStream& n);

}  // namespace luding::fit
