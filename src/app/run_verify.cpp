// `verify RESULT --code CODE` (docs/verify.md): the export run in the real code, against the replay.
#include "app/runs.hpp"
#include "app/verify.hpp"
#include "io/plot.hpp"
#include "io/verify_report.hpp"

namespace luding::app {

Reply run_verify(const Request& r) {
  const Command& self = command("verify");
  VerifyOptions o;
  o.code = *r.values.text("code");
  o.executable = r.values.text("executable").value_or("");
  o.phases = int(r.values.integer("phases").value_or(static_cast<long long>(*self.option("phases")->fallback)));
  o.dt = r.values.real("dt");
  o.parallel = int(r.values.integer("jobs").value_or(static_cast<long long>(*self.option("jobs")->fallback)));
  o.time_limit = r.values.real("time_limit").value_or(*self.option("time_limit")->fallback);
  o.keep = r.values.text("keep").value_or("");
  Reply out;
  out.doc = verify(r.path, o);
  if (r.hooks.note) r.hooks.note(io::verify_table(out.doc));
  if (!r.plot.empty()) {
    if (io::gnuplot_available())
      io::plot_verify(out.doc, r.plot);
    else if (r.hooks.note)
      r.hooks.note("ludingcal: --plot skipped: gnuplot not found (apt-get install gnuplot-nox)");
  }
  if (!out.doc.at("passed").get<bool>()) {
    out.failed = 1;
    out.failure = "verify: the real code differs from the replay by more than 1e-8 on some run";
  }
  return out;
}

}  // namespace luding::app
