// `export FILE --to CODE [--dt DT]` (docs/dialects.md "Exports"): ready-to-paste input for a DEM
// code from a CASE, a fit result or a `pairs` fit result.
#include "app/runs.hpp"
#include "dem/dialect.hpp"
#include "dem/exports.hpp"
#include "io/export.hpp"
#include "io/pairs.hpp"
#include "io/text.hpp"

namespace luding::app {

std::string export_footer() {
  std::string codes = "Codes:";
  for (const std::string& t : dem::export_targets()) codes += " " + t;  // the rows of dem::kCodes, then lammps
  return codes + " (lammps: elastic limit kp = k1, kc = 0, f0 = 0 only).";
}

Reply run_export(const Request& r) {
  const std::string code = *r.values.text("to");
  const std::optional<double> dt = r.values.real("dt");
  std::vector<std::string> shift;  // the replayed shift in e at another step, for the user
  Reply out;
  if (io::is_pairs_result(r.doc)) {  // several pairs: N × N matrices (docs/dialects.md "Several materials")
    out.text = io::export_pairs(r.doc, code, dt, &shift);
  } else {
    const io::ExportSource s =
        in_source(r, [&] { return io::export_source_of(r.doc, r.source.empty() ? "the document" : r.source); });
    out.text = io::export_at(s, code, dt, &shift);
    // A code without a constant pull-off force writes the law without it (a comment in the text
    // at most): say so where the user looks, with what to do instead.
    const dem::CodeTraits* t = dem::code_by_name(code);
    if (t && !t->f0 && s.c.law.f0 != 0.0)
      shift.push_back(code + " has no pull-off force f0: f0 = " + io::printable(io::show(nlohmann::json(s.c.law.f0))) +
                      " N is not in the text, so its pull-off is not reproduced; to calibrate for " + code +
                      ", fit through its replay (case.dem.code) with f0 fixed to 0");
  }
  if (r.hooks.note)
    for (const std::string& line : shift) r.hooks.note("export: " + line);
  return out;
}

}  // namespace luding::app
