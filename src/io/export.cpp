#include "export.hpp"

#include "dem.hpp"
#include "dem/exports.hpp"
#include "error.hpp"
#include "json_read.hpp"
#include "model/parameter_table.hpp"
#include "model/time_step.hpp"

namespace luding::io {

namespace {
// The fitted values (manual names) replace whatever form the case gave them in.
json fitted_case(const json& result, const std::string& file) {
  const json* input = nullptr;
  if (result.contains("configuration") && result.at("configuration").contains("input"))
    input = &result.at("configuration").at("input");
  if (!input || !result.contains("manual") || !result.at("manual").is_object())
    throw InputError("configuration.input", "not found in fit result " + printable(file) + " (re-run `ludingcal fit`)");
  json c = *input;
  json& contact = c["contact"];
  for (const model::ParameterRow* r :
       {&model::row("k1"), &model::row("kp"), &model::row("kc"), &model::row("phi_f"), &model::row("f0")}) {
    contact.erase(r->name);
    contact.erase(r->symbol);
  }
  contact.erase(model::row("V").name);  // the eq. (1) alternative to k1
  contact.update(result.at("manual"));
  const json& p = result.contains("parameters") ? result.at("parameters") : json::object();
  if (p.contains("e")) {
    contact.erase("gamma_n");
    contact[model::row("e").name] = p.at("e");
  } else if (p.contains("gamma_n")) {
    contact.erase(model::row("e").name);
    contact["gamma_n"] = p.at("gamma_n");
  }
  return c;
}
}  // namespace

Case load_export_source(const std::string& file) {
  const json j = read_json_file(file);
  try {
    return export_source(j, file);
  } catch (const InputError& e) {
    throw InputError(e.path(), e.message() + " (in " + printable(file) + ")");
  }
}

Case export_source(const nlohmann::json& j, const std::string& origin) {
  const bool fit = j.is_object() && j.contains("ludingcal") && j.at("ludingcal").is_object() &&
                   j.at("ludingcal").value("command", "") == "fit";
  return parse_case(fit ? fitted_case(j, origin) : j, Needs{.mass = true});
}

std::string export_case(const Case& c, const std::string& target) { return dem::export_text(export_input(c, target)); }

json fitted_export(const Case& c, const model::LawParams& fitted, const std::string& code,
                   const std::vector<double>& velocities) {
  ExportSource s{c, true, velocities, std::vector<double>(velocities.size(), NAN)};
  s.c.law = fitted;
  const std::optional<double> dt =
      c.dem.on ? std::nullopt : std::optional<double>(model::fixed_step(0.0, kContinuumStepsPerPeriod, c.pair.m_eff, fitted.kp));
  return {{"code", code}, {"text", export_at(s, code, dt)}};
}

}  // namespace luding::io
