#pragma once
// Plots through gnuplot (Debian's gnuplot-nox): data and script go to a temporary directory,
// gnuplot renders into a temporary file that is renamed onto the target (.svg or .png).
#include <string>
#include <vector>

namespace luding::io {

struct Series {
  std::string title;
  std::string style;  // gnuplot "with ..." clause, e.g. "lines lw 2 lc rgb '#1f77b4'"
  std::vector<std::vector<double>> rows;  // columns as the style needs (x y [yerr])
};

struct Plot {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
  std::vector<std::string> extra;  // raw gnuplot lines (labels, arrows)
};

bool gnuplot_available();
// Throws std::runtime_error when gnuplot is missing or fails; the target is then untouched.
void render(const std::vector<Plot>& panels, const std::string& file);

}  // namespace luding::io
