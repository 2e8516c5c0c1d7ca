#pragma once
// Outputs of the work-precision program: JSON (all points, the summary, the machine), gnuplot
// data blocks and a gnuplot script for the plots, and a text summary on stdout.
#include <string>
#include <vector>

#include "results.hpp"

namespace luding::bench {

// /proc/loadavg's first three fields ("" where it cannot be read).
std::string load_average();

void write_report(const Options& o, const std::vector<CaseResult>& cases, const std::vector<GridPoint>& grid,
                  const Summary& s, const std::string& load_before);

// Writes DIR/work_precision*.dat and DIR/work_precision.gp (plots into DIR/*.svg).
void write_plot_files(const std::string& dir, const std::vector<CaseResult>& cases, const std::vector<GridPoint>& grid,
                      const Summary& s);

void print_summary(const Summary& s);

}  // namespace luding::bench
