#pragma once
// The model.md §5 parameter table as a dem::Params of a given code (k1 = 100, kp = 500, kc = 100,
// φf = 0.05, a12 = 0.5: δ* = 0.03125) and a quasi-static path walker (one call per step).
#include <cmath>
#include <vector>

#include "dem/dialect.hpp"
#include "dem/law.hpp"
#include "section5.hpp"

inline luding::dem::Params table(luding::dem::Code code, double kc = 100) {
  const luding::model::LawParams law = luding::testing::table(kc);
  luding::dem::Params p;
  p.code = code;
  p.a12 = law.a12;
  return luding::dem::with_law(p, law);
}

// Calls the routine at `steps` equal steps from a to b (a excluded); returns the last result.
inline luding::dem::Force walk(const luding::dem::Params& p, luding::dem::State& s, double a, double b, int steps) {
  luding::dem::Force f;
  for (int k = 1; k <= steps; ++k) {
    f = luding::dem::contact_force(p, s, a + (b - a) * k / steps, 0.0);
    s = f.next;
  }
  return f;
}
