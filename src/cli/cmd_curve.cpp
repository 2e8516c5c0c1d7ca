#include "cmd_curve.hpp"

#include <map>
#include <stdexcept>
#include <string>

#include "branch_style.hpp"
#include "dem_hooks.hpp"
#include "io/plot.hpp"
#include "io/result_stream.hpp"
#include "io/results.hpp"

namespace luding::cli {

CLI::App* setup_curve(CLI::App& app, CurveOptions& o) {
  CLI::App* cmd = app.add_subcommand("curve", "Quasi-static force-overlap curve along the case's `path`");
  cmd->add_option("case", o.case_file, "CASE.json")->required()->check(CLI::ExistingFile);
  cmd->add_option("--points", o.points, "Dense points per vertex interval (0: vertices only)")
      ->check(CLI::Range(0, 100000));
  add_output_options(*cmd, o.out);
  return cmd;
}

namespace {
// Dense points are held in memory (48 bytes each): --points × vertex intervals is capped.
constexpr std::size_t kMaxCurvePoints = 2000000;

engine::Curve checked_curve(const io::Case& c, int points) {
  engine::Curve curve = engine::quasi_static_curve(c.law, c.path, 0);
  if (points <= 0) return curve;
  const std::size_t intervals = curve.vertices.size() - 1;
  if (std::size_t(points) * intervals + 1 > kMaxCurvePoints)
    throw std::invalid_argument("--points: " + std::to_string(points) + " points on each of the " +
                                std::to_string(intervals) + " vertex intervals exceed the limit of " +
                                std::to_string(kMaxCurvePoints) + " points; give fewer points or a shorter path");
  return engine::quasi_static_curve(c.law, c.path, points);
}

nlohmann::json curve_head(const io::Case& c) {
  nlohmann::json j = result_header("curve", c);
  j["derived"] = io::derived_json(c.law, c.pair);
  if (c.dem.on) add_dem_curve(c, j);  // docs/dialects.md "Quasi-static replay"
  return j;
}
}  // namespace

// The JSON result, read back from the streamed text (used by `check`).
nlohmann::json curve_result(const io::Case& c, int points, engine::Curve* curve_out) {
  const engine::Curve curve = checked_curve(c, points);
  std::string text;
  io::Output memory = io::Output::in_memory(text);
  io::stream_curve(curve, curve_head(c), false, memory);
  memory.commit();
  if (curve_out) *curve_out = curve;
  return nlohmann::json::parse(text);
}

namespace {
void plot_curve(const engine::Curve& curve, const std::string& file) {
  io::Plot p{"Luding normal force along the path", "overlap {/Symbol d} [m]", "normal force F_n [N]", false, false, {}, {}};
  std::map<model::Branch, std::size_t> index;
  for (std::size_t i = 0; i + 1 < curve.vertices.size(); ++i) {
    const auto& a = curve.vertices[i];
    const auto& b = curve.vertices[i + 1];
    if (!index.count(a.branch)) {
      index[a.branch] = p.series.size();
      p.series.push_back({model::branch_name(a.branch), branch_style(a.branch), {}});
    }
    auto& rows = p.series[index[a.branch]].rows;
    rows.insert(rows.end(), {{a.overlap, a.force}, {b.overlap, b.force}, {}});
  }
  io::Series vertices{"vertices", "points pt 7 ps 0.6 lc rgb 'black'", {}};
  for (const auto& v : curve.vertices) vertices.rows.push_back({v.overlap, v.force});
  p.series.push_back(vertices);
  p.extra.push_back("set xzeroaxis lt -1");
  io::render({p}, file);
}
}  // namespace

int run_curve(const CurveOptions& o) {
  return guarded([&] {
    const io::Case c = io::load_case(o.case_file, io::Needs{.path = true});
    io::Output out = open_output(o.out);
    const engine::Curve curve = checked_curve(c, o.points);
    if (!o.out.plot.empty()) plot_curve(curve, o.out.plot);
    io::stream_curve(curve, curve_head(c), o.out.csv, out);
    out.commit();
  });
}

}  // namespace luding::cli
