// `params`: the contact parameter table (io/parameters.hpp) as Markdown, and as records in
// Python (the same rows).
#include <cmath>

#include "app/runs.hpp"
#include "io/parameters.hpp"

namespace luding::app {

namespace {
nlohmann::json records() {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& p : io::contact_parameters()) {
    const char* free = p.free == model::Free::yes ? "yes" : p.free == model::Free::later ? "later" : "no";
    rows.push_back({{"name", p.name},
                    {"symbol", p.symbol},
                    {"symbol_in_contact", p.symbol_in_contact},
                    {"unit", p.unit},
                    {"restriction", io::bound_of(p.domain).describe()},
                    {"default", std::isnan(p.fallback) ? nlohmann::json(nullptr) : nlohmann::json(p.fallback)},
                    {"fit_free", free},
                    {"doc", p.doc}});
  }
  return rows;
}
}  // namespace

Reply run_params(const Request&) {
  Reply out;
  out.text = io::parameters_markdown();
  out.doc = records();
  return out;
}

}  // namespace luding::app
