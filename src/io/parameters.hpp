#pragma once
// Validation against the parameter table (model/parameter_table.hpp) and its Markdown form
// (`ludingcal params`, docs/parameters.md).
#include <span>
#include <string>

#include "model/parameter_table.hpp"

namespace luding::io {

struct Bound {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  // Named by interval notation, so no call site spells the two bools.
  static constexpr Bound closed(double lo, double hi) { return {lo, hi, false, false}; }      // [lo, hi]
  static constexpr Bound open_closed(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  static constexpr Bound closed_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
  static constexpr Bound open(double lo, double hi) { return {lo, hi, true, true}; }          // (lo, hi)
  bool contains(double x) const;
  std::string describe() const;  // e.g. "must be > 1"
};

Bound bound_of(const model::Domain& d);

std::span<const model::ParameterRow> contact_parameters();
// By manual name or symbol; std::out_of_range when the table has no such row.
const model::ParameterRow& parameter(const std::string& name_or_symbol);

// The table as Markdown (`ludingcal params`; docs/parameters.md is this text, checked by a test).
std::string parameters_markdown();

// Check x against the named parameter's restriction; throws InputError(path, "must be ..., got x").
double check_bound(const std::string& path, const Bound& b, double x);

}  // namespace luding::io
