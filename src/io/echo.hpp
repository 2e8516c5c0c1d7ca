#pragma once
// The configuration echo of every result (docs/cli.md): one function, so `collide`,
// `check`, `sweep`, `curve` and `fit` echo a case the same way. The law-derived values are read
// from the case's law, so a case with fitted parameters echoes the fitted values.
#include <nlohmann/json.hpp>
#include <string>

#include "io/case.hpp"

namespace luding::io {

// {input, contact (resolved: k1 ... δc, δ*, switches), pair, solver, and what the parser added}.
nlohmann::json to_json(const Case& c);

// Header of every JSON result: tool, version, command, to_json(c), notes.
nlohmann::json result_header(const std::string& command, const Case& c);

// The fixed Verlet step a case's solver takes (model::fixed_step, as integrate/verlet.cpp);
// NaN for other methods.
double verlet_dt(const Case& c);

}  // namespace luding::io
