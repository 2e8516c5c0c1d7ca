// `verify --plot` (docs/verify.md): e against v0 — the data, the replay's band over the start
// phases (min..max about the mean) and every real run's e.
#include "plot.hpp"
#include "verify.hpp"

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

}  // namespace luding::io
