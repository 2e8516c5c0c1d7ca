#include "parameters.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "error.hpp"

namespace luding::io {

bool Bound::contains(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Bound::describe() const {
  std::ostringstream s;
  s.precision(12);
  const bool has_lo = lo > -1e307, has_hi = hi < 1e307;
  if (has_lo && has_hi) {
    s << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
  } else if (has_lo) {
    s << "must be " << (lo_open ? "> " : ">= ") << lo;
  } else if (has_hi) {
    s << "must be " << (hi_open ? "< " : "<= ") << hi;
  } else {
    s << "must be finite";
  }
  return s.str();
}

double check_bound(const std::string& path, const Bound& b, double x) {
  if (b.contains(x)) return x;
  // Name the side that is violated (the far side of a range is a sanity limit, see the table).
  const bool low = b.lo_open ? !(x > b.lo) : !(x >= b.lo);
  const bool two_sided = b.lo > -1e307 && b.hi < 1e307 && b.lo_open && !b.hi_open && b.hi <= 1.0;
  Bound side = b;
  if (!two_sided) {
    if (low)
      side.hi = 1e308, side.hi_open = false;
    else
      side.lo = -1e308, side.lo_open = false;
  }
  std::ostringstream s;
  s.precision(15);
  s << side.describe() << ", got " << x;
  throw InputError(path, s.str());
}

Bound bound_of(const model::Domain& d) { return {d.lo, d.hi, d.lo_open, d.hi_open}; }

std::span<const model::ParameterRow> contact_parameters() { return model::kParameters; }

const model::ParameterRow& parameter(const std::string& key) {
  const std::size_t i = model::row_index(key);
  if (i == model::kParameterCount) throw std::out_of_range("no contact parameter " + key);
  return model::kParameters[i];
}

namespace {
const char* free_text(model::Free f) {
  switch (f) {
    case model::Free::yes: return "yes";
    case model::Free::later: return "not yet";
    case model::Free::no: return "";
  }
  return "";
}

std::string fallback_text(double x) {
  if (std::isnan(x)) return "none";
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

std::string parameters_markdown() {
  std::ostringstream s;
  s << "# Contact parameters\n\n"
       "Generated from the parameter table (src/model/parameter_table.hpp) by `ludingcal params > "
       "docs/parameters.md`;\na test fails when this file and the table differ.\n\n"
       "`contact` of CASE.json takes the manual-page names (docs/model.md section 2); where the key column "
       "also\nshows the symbol, the symbol gives the absolute value instead (kp and kc in N/m, not "
       "ratios to k1).\nOne quantity may not be given twice. A fit's `free` block and the `parameters` and "
       "`truth` blocks of\nTARGET.json and the fit result use the symbols; `manual` uses the names. "
       "\"not yet\": the row can be made\nfree by its one flag in the table once the fit can set it. Default \"none\": "
       "the quantity must be given\nwhere it "
       "applies (k1 or its eq. (1) alternative; the viscous ones with viscous on).\n\n";
  s << "| contact key | symbol | unit | restriction | default | fit `free` | meaning |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& p : contact_parameters())
    s << "| " << p.name << (p.symbol_in_contact ? std::string(" or ") + p.symbol + " (absolute)" : "") << " | "
      << p.symbol << " | " << p.unit << " | " << bound_of(p.domain).describe() << " | " << fallback_text(p.fallback)
      << " | " << free_text(p.free) << " | " << p.doc << " |\n";
  return s.str();
}

}  // namespace luding::io
