#include "command_plots.hpp"

#include <map>

#include "branch_style.hpp"
#include "plot.hpp"

namespace luding::io {

// Two panels: the force–overlap loop of the collision, and δ(t), coloured by branch.
void plot_collision(const model::CollisionResult& r, const std::string& title, const std::string& file) {
  Plot loop{"force-overlap loop of the collision", "overlap {/Symbol d}", "normal force F_n", false, false, {}, {}, "m", "N"};
  Plot time{"overlap history", "time t", "overlap {/Symbol d}", false, false, {}, {}, "s", "m"};
  std::map<model::Branch, std::size_t> index;
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    const auto& a = r.trajectory[i];
    const auto& b = r.trajectory[i + 1];
    if (!index.count(a.branch)) {
      index[a.branch] = loop.series.size();
      loop.series.push_back({model::branch_name(a.branch), branch_style(a.branch), {}});
      time.series.push_back({model::branch_name(a.branch), branch_style(a.branch), {}});
    }
    const std::size_t k = index[a.branch];
    loop.series[k].rows.insert(loop.series[k].rows.end(), {{a.overlap, a.force}, {b.overlap, b.force}, {}});
    time.series[k].rows.insert(time.series[k].rows.end(), {{a.t, a.overlap}, {b.t, b.overlap}, {}});
  }
  Series ev{"events", "points pt 7 ps 0.7 lc rgb 'black'", {}};
  for (const auto& e : r.events) ev.rows.push_back({e.t, e.overlap});
  time.series.push_back(ev);
  loop.extra.push_back("set xzeroaxis lt -1");
  render({loop, time}, file, title);
}

}  // namespace luding::io
