#pragma once
// Sources of `ludingcal export`: a CASE.json, or a fit result whose fitted parameters replace
// the embedded case's (docs/dialects.md "Exports").
#include <string>

#include "case.hpp"

namespace luding::io {

// A fit result is recognised by "ludingcal": {"command": "fit"}; anything else is a CASE.json.
Case load_export_source(const std::string& file);

}  // namespace luding::io
