#pragma once
// The one table of contact parameters (name, symbol, unit, restriction, doc). It feeds
// validation, `ludingcal params`, docs/parameters.md and the fit's bounds.
#include <string>
#include <vector>

namespace luding::io {

struct Bound {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  bool contains(double x) const;
  std::string describe() const;  // e.g. "must be > 1"
};

struct ParamSpec {
  const char* name;    // manual-page name (contact.<name>)
  const char* symbol;  // symbol accepted as an absolute alternative ("" if none)
  const char* unit;
  Bound bound;
  const char* doc;
};

const std::vector<ParamSpec>& contact_parameters();
const ParamSpec& parameter(const std::string& name_or_symbol);

// Check x against the named parameter's restriction; throws InputError(path, "must be ..., got x").
double check_bound(const std::string& path, const Bound& b, double x);

}  // namespace luding::io
