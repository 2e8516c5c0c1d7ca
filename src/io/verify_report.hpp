#pragma once
// The report of `ludingcal verify` (app/verify.hpp): its table for stderr and its plot.
#include <nlohmann/json.hpp>
#include <string>

namespace luding::io {

// The table of the points (one line per datum) for stderr.
std::string verify_table(const nlohmann::json& result);
// --plot: data, the replay's band (min..max over the phases) and the real code's points.
void plot_verify(const nlohmann::json& result, const std::string& file);

}  // namespace luding::io
