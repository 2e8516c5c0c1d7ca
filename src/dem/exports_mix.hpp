#pragma once
// Per-type material values from per-pair fits (issue 20 item 2): codes that store parameters per
// material and combine two materials by a mixing rule (Yade, Woo, LIGGGHTS hooke/hysteresis'
// youngsModulus). The values of each type are solved from the pairs, then every pair is checked
// against the code's own rule; a pair the rule cannot reproduce is refused by name.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "exports_multi.hpp"

namespace luding::dem {

// One material parameter of a code and how the code mixes it for a pair.
struct MixedParameter {
  std::string name;  // the code's name, for messages
  std::string rule;  // the code's rule with its source, for messages
  std::function<double(const PairExport&)> target;                                    // the fitted pair's value
  std::function<double(const PairExport&, double a, double b)> mix;                   // the code's pair value of types i, j
  std::function<double(const PairExport&)> self;                                      // a type's value from its own pair (i, i)
  std::function<double(const PairExport&, double known, bool known_is_i)> other;      // the other type's (NaN: impossible)
};

// The value of every type (1 … n): from its own pair, then from cross pairs with a type already
// known. Throws std::invalid_argument naming the pair, the parameter and the rule when the code's
// mix of the solved values differs from a pair's fitted value by more than 1e-9 relative.
std::map<int, double> solve_types(const MixedParameter& p, const std::vector<PairExport>& pairs, int n,
                                  const std::string& code);

// The harmonic mean 2ab/(a + b) (Yade's `reduced`, LudingPM.cpp:91-94: a zero term is left out,
// so reduced(0, b) = 2b and reduced(0, 0) = 0) and its inverse.
double yade_reduced(double a, double b);
double yade_reduced_other(double known, double c);
// min(a, b) and its inverse (the other's value c when c < known, known when c = known, else NaN).
double min_other(double known, double c);

}  // namespace luding::dem
