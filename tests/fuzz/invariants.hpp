#pragma once
// What a validated case promises (docs/model.md §2 restrictions, finite derived quantities);
// shared by the CASE.json and TARGET.json fuzz checks. A violation calls fail(target, ...).
#include <string>

#include "io/case.hpp"
#include "model/params.hpp"

namespace luding::fuzz {

std::string num(double x);  // %.17g

// Free fit parameters may be NaN placeholders (io/target.hpp): `nan_ok` lists those symbols
// ("k1 kp kc phi_f f0"); an invariant involving a NaN placeholder is skipped.
void check_law(const char* target, const model::LawParams& p, const std::string& nan_ok = "");

// Law, geometry, impact, path, sweep and solver settings of a case parsed with `needs`.
void check_case(const char* target, const io::Case& c, const io::Needs& needs, const std::string& nan_ok = "");

}  // namespace luding::fuzz
