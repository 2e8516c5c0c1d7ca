#pragma once
// Plots through gnuplot (Debian's gnuplot-nox): data and script go to a private directory
// (mkdtemp) in which gnuplot runs without a shell and renders under a fixed name; the script
// names only those files (never the user's file, directory or $TMPDIR), and the figure is then
// written onto the target through Output (atomic). Text in the script has no control bytes.
#include <string>
#include <vector>

namespace luding::io {

struct Series {
  std::string title;
  std::string style;                      // gnuplot "with ..." clause, e.g. "lines lw 2 lc rgb '#1f77b4'"
  std::vector<std::vector<double>> rows;  // columns as the style needs (x y [yerr])
};

// xunit / yunit: an SI unit ("m", "N", "s") the axis is shown in with a prefix (µm, mN, ms) chosen
// from the data; the columns are scaled for gnuplot, never the caller's rows. Empty: the label
// carries its own unit and the data are drawn as they are.
struct Plot {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
  std::vector<std::string> extra;  // raw gnuplot lines (labels, arrows), in the plotted units
  std::string xunit, yunit;
};

// The prefix for values up to `largest` (|x| in [1, 1000) after scaling): {"µ", 1e-6} for 3e-5.
struct Prefix {
  const char* symbol;
  double factor;
};
Prefix si_prefix(double largest);

bool gnuplot_available();
// Throws std::runtime_error when gnuplot is missing or fails; the target is then untouched.
// `title` (the case description) heads the whole figure when not empty.
void render(const std::vector<Plot>& panels, const std::string& file, const std::string& title = "");
// Checks the file name before anything is computed: std::invalid_argument unless .svg or .png.
void check_plot_file(const std::string& file);

}  // namespace luding::io
