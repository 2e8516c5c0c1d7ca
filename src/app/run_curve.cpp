// `curve CASE.json` (docs/cli.md): the quasi-static force-overlap curve along the case's path.
#include "app/results.hpp"
#include "app/runs.hpp"
#include "io/command_plots.hpp"
#include "io/result_stream.hpp"

namespace luding::app {

Reply run_curve(const Request& r) {
  const io::Case c = read_case(r, io::Needs{.path = true}, false);
  engine::Curve curve = checked_curve(c, int(r.values.integer("points").value_or(0)));
  if (!r.plot.empty()) io::plot_curve(curve, c.description, r.plot);
  Reply out;
  std::string text;
  io::Output memory = io::Output::in_memory(text);
  io::stream_curve(curve, curve_head(c), r.csv, r.stream ? *r.stream : memory, c.dem.on ? &c : nullptr);
  if (!r.stream) {
    memory.commit();
    out.doc = nlohmann::json::parse(text);
  }
  if (r.keep_dense) out.curve = std::move(curve);
  return out;
}

}  // namespace luding::app
