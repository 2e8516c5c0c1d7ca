#pragma once
// `ludingcal export` (docs/dialects.md "Exports"): its sources — a CASE.json, or a fit result
// whose fitted parameters replace the embedded case's — and its text.
#include <optional>
#include <string>
#include <vector>

#include "case.hpp"
#include "model/params.hpp"
#include "model/time_step.hpp"

namespace luding::io {

// A fit result is recognised by "ludingcal": {"command": "fit"}; anything else is a CASE.json.
Case load_export_source(const std::string& file);
// The same from a document already in memory (the Python module); `origin` names it in messages.
Case export_source(const nlohmann::json& document, const std::string& origin);

// The export text of a case for `target` (a dem::export_targets() entry); throws InputError /
// std::invalid_argument with the reason when the code cannot express the parameters.
std::string export_case(const Case& c, const std::string& target);
// `fit --export CODE`: {"code", "text"} for the case with the fitted law, as `export` of the fit
// result (export_at) at the fit's dem step; a fit of the continuum law is exported at t_c/50 on kp
// with the replayed shift in e at the data's `velocities` (the fit cannot be refused afterwards).
nlohmann::json fitted_export(const Case& c, const model::LawParams& fitted, const std::string& code,
                             const std::vector<double>& velocities = {});

// A source with what the time-step rule needs (docs/dialects.md "Time step"): whether it is a fit
// and the head-on restitution data it was fitted to (a case: its impact velocity, no datum).
// The steps per contact period t_c = pi sqrt(m*/kp) of the export of a continuum fit without --dt
// (the DEM rule of thumb t_c/50, docs/dialects.md "Time step").
inline constexpr double kContinuumStepsPerPeriod = model::kMercuryStepsPerPeriod;

struct ExportSource {
  Case c;  // the fitted law in the embedded case (its `dem` is what the fit assumed)
  bool fit = false;
  std::vector<double> velocities, measured;  // measured: NaN for a case's impact velocity
};
ExportSource read_export_source(const std::string& file);
ExportSource export_source_of(const nlohmann::json& document, const std::string& origin);

// The step an export or verify runs at: `dt` when given, else the fit's `dem` step (a case's
// dem step, or MercuryDPM's t_c/50 for a case without dem: 0 here). A fit of the continuum law
// without `dt` takes t_c/kContinuumStepsPerPeriod (the fit assumed dt -> 0: any fixed step shifts
// e, and export_at states by how much). InputError("--dt") for a non-positive `dt` and for one at
// or above the stability limit 2 sqrt(m*/kp).
double export_step(const ExportSource& s, std::optional<double> dt);

// The export at export_step(s, dt). When the step or the code is not the one the source assumed,
// the text states the shift in e at the source's velocities (replayed); `shift` receives those
// lines (for stderr).
std::string export_at(const ExportSource& s, const std::string& target, std::optional<double> dt,
                      std::vector<std::string>* shift = nullptr);

}  // namespace luding::io
