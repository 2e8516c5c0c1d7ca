// What `verify` shows (docs/verify.md): the table on stderr, and --plot, e against v0 — the data,
// the replay's band over the start phases (min..max about the mean) and every real run's e.
#include <cstdio>

#include "plot.hpp"
#include "verify_report.hpp"

namespace luding::io {

void plot_verify(const nlohmann::json& r, const std::string& file) {
  Series data{"data", "points pt 7 ps 1.0 lc rgb '#d62728'", {}};
  Series replay{"replay (mean, min..max over the phases)", "yerrorbars pt 6 ps 1.4 lc rgb '#1f77b4'", {}};
  Series real{"real " + r.at("code").get<std::string>() + " runs", "points pt 2 ps 1.2 lc rgb '#2ca02c'", {}};
  for (const nlohmann::json& p : r.at("points")) {
    const double v = p.at("velocity").get<double>();
    if (!p.at("data").is_null()) data.rows.push_back({v, p.at("data").get<double>()});
    const nlohmann::json& b = p.at("replay");
    replay.rows.push_back({v, b.at("mean").get<double>(), b.at("min").get<double>(), b.at("max").get<double>()});
  }
  for (const nlohmann::json& run : r.at("runs"))
    real.rows.push_back({run.at("velocity").get<double>(), run.at("real").get<double>()});
  Plot p{"ludingcal verify: the export in the real code", "approach velocity v_0 [m/s]", "restitution e", true, false,
         {}, {}, "", ""};
  p.extra = {"set key inside bottom left box opaque"};  // one panel: the key inside, no empty margin
  p.series = {replay, real};
  if (!data.rows.empty()) p.series.insert(p.series.begin(), data);
  render({p}, file, r.at("source").get<std::string>());
}

std::string verify_table(const nlohmann::json& r) {
  auto f = [](const char* fmt, double x) {
    char b[40];
    std::snprintf(b, sizeof b, fmt, x);
    return std::string(b);
  };
  std::string t = "verify " + r.at("code").get<std::string>() + " (" + r.at("executable").get<std::string>() +
                  ", dt = " + f("%.6g", r.at("dt").get<double>()) + " s, " + std::to_string(r.at("phases").get<int>()) +
                  " phases)\n| pair | v [m/s] | data | replay mean [min, max] | real mean [min, max] | real - replay | worst rel. |\n|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& p : r.at("points")) {
    const nlohmann::json &a = p.at("replay"), &b = p.at("real");
    const nlohmann::json& w = p.at("largest_relative_difference");
    t += "| " + p.at("pair").get<std::string>() + " | " + f("%.6g", p.at("velocity").get<double>()) + " | " +
         (p.at("data").is_null() ? std::string("-") : f("%.4f", p.at("data").get<double>())) + " | " +
         f("%.8f", a.at("mean").get<double>()) + " [" + f("%.6f", a.at("min").get<double>()) + ", " +
         f("%.6f", a.at("max").get<double>()) + "] | " + f("%.8f", b.at("mean").get<double>()) + " [" +
         f("%.6f", b.at("min").get<double>()) + ", " + f("%.6f", b.at("max").get<double>()) + "] | " +
         f("%.1e", p.at("difference").get<double>()) + " | " +
         (w.is_string() ? std::string("inf") : f("%.1e", w.get<double>())) + " |\n";
  }
  const nlohmann::json& tm = r.at("timing");
  return t + std::to_string(r.at("runs").size()) + " runs in " + std::to_string(r.at("scripts").size()) +
         " scripts: " + (r.at("passed").get<bool>() ? "all" : "NOT all") + " within " +
         f("%.0e", r.at("tolerance").get<double>()) + " of the replay; " + f("%.2f", tm.at("seconds").get<double>()) +
         " s (runs' own " + f("%.2f", tm.at("run_seconds_sum").get<double>()) + " s, " +
         std::to_string(tm.at("parallel").get<int>()) + " at a time)\n";
}

}  // namespace luding::io
