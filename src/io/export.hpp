#pragma once
// `ludingcal export` (docs/dialects.md "Exports"): its sources — a CASE.json, or a fit result
// whose fitted parameters replace the embedded case's — and its text.
#include <string>

#include "case.hpp"
#include "model/params.hpp"

namespace luding::io {

// A fit result is recognised by "ludingcal": {"command": "fit"}; anything else is a CASE.json.
Case load_export_source(const std::string& file);
// The same from a document already in memory (the Python module); `origin` names it in messages.
Case export_source(const nlohmann::json& document, const std::string& origin);

// The export text of a case for `target` (a dem::export_targets() entry); throws InputError /
// std::invalid_argument with the reason when the code cannot express the parameters.
std::string export_case(const Case& c, const std::string& target);
// `fit --export CODE`: {"code", "text"} for the case with the fitted law.
nlohmann::json fitted_export(const Case& c, const model::LawParams& fitted, const std::string& code);

}  // namespace luding::io
