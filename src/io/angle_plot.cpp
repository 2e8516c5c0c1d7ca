// The plot of an angle sweep (sweep.angles): the Maw–Barber–Fawcett presentation of oblique
// impacts — the tangential restitution e_t and the rebound angle of the centres against the
// impact angle (Maw, Barber & Fawcett, Wear 38:101, 1976; Kharaz, Gorham & Salman 2001 plot the
// same two), one panel each, the normal restitution e_n beside e_t.
#include <cmath>

#include "command_plots.hpp"
#include "plot.hpp"

namespace luding::io {

void plot_angle_sweep(const std::vector<double>& angle_deg, const std::vector<AnglePoint>& points,
                      const std::string& title, const std::string& file) {
  Plot et{"restitution against the impact angle", "impact angle from the normal [deg]", "restitution",
          false, false, {}, {}, "", ""};
  Plot rebound{"rebound angle of the centres (first-contact frame)", "impact angle from the normal [deg]",
               "rebound angle [deg]", false, false, {}, {}, "", ""};
  Series e_t{"e_t (contact point)", "linespoints pt 7 ps 0.5 lw 2 lc rgb '#d62728'", {}};
  Series e_n{"e_n", "linespoints pt 5 ps 0.4 lw 1 lc rgb '#1f77b4'", {}};
  Series r{"rebound angle", "linespoints pt 7 ps 0.5 lw 2 lc rgb '#2ca02c'", {}};
  Series in{"impact angle (mirror rebound)", "lines dt 2 lw 1 lc rgb 'gray40'", {}};
  for (std::size_t i = 0; i < angle_deg.size(); ++i) {  // a captured point has no outcome: a gap
    const AnglePoint& p = points[i];
    auto row = [&](Series& s, double y) { s.rows.push_back(std::isfinite(y) ? std::vector<double>{angle_deg[i], y}
                                                                            : std::vector<double>{}); };
    row(e_t, p.restitution_tangential);
    row(e_n, p.restitution);
    row(r, p.rebound_angle_deg);
    in.rows.push_back({angle_deg[i], angle_deg[i]});
  }
  et.series = {e_t, e_n};
  et.extra.push_back("set xzeroaxis lt -1");
  rebound.series = {r, in};
  render({et, rebound}, file, title);
}

}  // namespace luding::io
