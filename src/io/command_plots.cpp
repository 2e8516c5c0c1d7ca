#include "command_plots.hpp"

#include <algorithm>
#include <map>

#include "branch_style.hpp"
#include "number_format.hpp"
#include "plot.hpp"

namespace luding::io {

namespace {
// The series of branch b in every panel (one per branch, in the order of first use): its index.
std::size_t branch_series(std::map<model::Branch, std::size_t>& index, model::Branch b,
                          std::initializer_list<Plot*> panels) {
  const auto it = index.find(b);
  if (it != index.end()) return it->second;
  const std::size_t k = (*panels.begin())->series.size();
  for (Plot* p : panels) p->series.push_back({model::branch_name(b), branch_style(b), {}});
  return index[b] = k;
}
}  // namespace

// Two panels: the force–overlap loop of the collision, and δ(t), coloured by branch.
void plot_collision(const model::CollisionResult& r, const std::string& title, const std::string& file) {
  Plot loop{
      "force-overlap loop of the collision", "overlap {/Symbol d}", "normal force F_n", false, false, {}, {}, "m", "N"};
  Plot time{"overlap history", "time t", "overlap {/Symbol d}", false, false, {}, {}, "s", "m"};
  std::map<model::Branch, std::size_t> index;
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
    const auto& a = r.trajectory[i];
    const auto& b = r.trajectory[i + 1];
    const std::size_t k = branch_series(index, a.branch, {&loop, &time});
    loop.series[k].rows.insert(loop.series[k].rows.end(), {{a.overlap, a.force}, {b.overlap, b.force}, {}});
    time.series[k].rows.insert(time.series[k].rows.end(), {{a.t, a.overlap}, {b.t, b.overlap}, {}});
  }
  Series ev{"events", "points pt 7 ps 0.7 lc rgb 'black'", {}};
  for (const auto& e : r.events) ev.rows.push_back({e.t, e.overlap});
  time.series.push_back(ev);
  loop.extra.push_back("set xzeroaxis lt -1");
  render({loop, time}, file, title);
}

void plot_curve(const engine::Curve& curve, const std::string& title, const std::string& file) {
  Plot p{
      "Luding normal force along the path", "overlap {/Symbol d}", "normal force F_n", false, false, {}, {}, "m", "N"};
  std::map<model::Branch, std::size_t> index;
  for (std::size_t i = 0; i + 1 < curve.vertices.size(); ++i) {
    const auto& a = curve.vertices[i];
    const auto& b = curve.vertices[i + 1];
    auto& rows = p.series[branch_series(index, a.branch, {&p})].rows;
    rows.insert(rows.end(), {{a.overlap, a.force}, {b.overlap, b.force}, {}});
  }
  Series vertices{"vertices", "points pt 7 ps 0.6 lc rgb 'black'", {}};
  for (const auto& v : curve.vertices) vertices.rows.push_back({v.overlap, v.force});
  p.series.push_back(vertices);
  p.extra.push_back("set xzeroaxis lt -1");
  render({p}, file, title);
}

void plot_sweep(const std::vector<double>& v, const std::vector<double>& e,
                const std::vector<std::pair<double, double>>& windows, const std::string& title,
                const std::string& file) {
  Plot p{"normal restitution vs impact velocity",
         "impact velocity v_0 [m/s]",
         "restitution e_n",
         true,
         false,
         {},
         {},
         "",
         ""};
  Series line{"e_n", "linespoints pt 7 ps 0.5 lw 2 lc rgb '#1f77b4'", {}};
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return v[a] < v[b]; });
  for (auto i : order) line.rows.push_back({v[i], e[i]});
  p.series.push_back(line);
  for (const auto& w : windows)
    p.extra.push_back("set object rect from " + number_text(w.first) + ", graph 0 to " + number_text(w.second) +
                      ", graph 1 fc rgb '#d62728' fs transparent solid 0.15 noborder behind");
  p.extra.push_back("set yrange [0:1.05]");
  render({p}, file, title);
}

}  // namespace luding::io
