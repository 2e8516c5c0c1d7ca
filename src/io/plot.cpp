#include "plot.hpp"

#include "error.hpp"
#include "output.hpp"

#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace luding::io {

namespace fs = std::filesystem;

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

Prefix si_prefix(double largest) {
  static constexpr Prefix kPrefixes[] = {{"p", 1e-12}, {"n", 1e-9}, {"µ", 1e-6}, {"m", 1e-3},
                                         {"", 1.0},    {"k", 1e3},  {"M", 1e6},  {"G", 1e9}};
  if (!(largest > 0.0) || !std::isfinite(largest)) return kPrefixes[4];
  Prefix best = kPrefixes[0];
  for (const Prefix& p : kPrefixes)
    if (largest >= p.factor) best = p;  // the largest prefix with a value of at least 1
  return best;
}

namespace {
bool supported(const std::string& file) {
  const std::string ext = fs::path(file).extension().string();
  return ext == ".svg" || ext == ".png";
}

std::string terminal(const std::string& file, std::size_t panels) {
  const std::string ext = fs::path(file).extension().string();
  const std::string size = std::to_string(900) + "," + std::to_string(560 * panels);
  if (ext == ".svg") return "set terminal svg size " + size + " dynamic enhanced font 'Helvetica,13'";
  if (ext == ".png") return "set terminal pngcairo size " + size + " enhanced font 'Helvetica,11'";
  throw std::runtime_error("--plot: file must end in .svg or .png, got " + file);
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += c;
  }
  out += '\'';
  return out;
}

// A figure title as a double-quoted gnuplot string, broken at spaces into lines of at most 90
// characters (a case description is often a sentence or two; one line would run off the figure).
std::string title_string(const std::string& s) {
  std::string out = "\"", word;
  std::size_t line = 0;
  auto flush = [&] {
    if (word.empty()) return;
    if (line > 0 && line + 1 + word.size() > 90)
      out += "\\n", line = 0;
    else if (line > 0)
      out += ' ', ++line;
    out += word;
    line += word.size();
    word.clear();
  };
  for (char c : s) {
    if (c == ' ' || c == '\n')
      flush();
    else if (c == '`')
      word += '\'';  // backquotes would be command substitution in gnuplot
    else if (c == '"' || c == '\\')
      word += std::string("\\") + c;
    else
      word += c;
  }
  flush();
  return out + "\"";
}

// Every file of the private directory is registered, so a signal can remove them and the directory.
std::ofstream create(const fs::path& file, std::vector<CleanupEntry>& entries) {
  entries.emplace_back(file.string(), false);
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return out;
}

// Largest |value| of one column over every series (0 when there is none).
double largest(const Plot& p, std::size_t column) {
  double m = 0.0;
  for (const auto& s : p.series)
    for (const auto& row : s.rows)
      if (row.size() > column && std::isfinite(row[column])) m = std::max(m, std::fabs(row[column]));
  return m;
}

// The axis label with its prefixed unit, and the factor that divides its columns.
std::pair<std::string, double> axis(const std::string& label, const std::string& unit, double max) {
  if (unit.empty()) return {label, 1.0};
  const Prefix pre = si_prefix(max);
  return {label + " [" + pre.symbol + unit + "]", pre.factor};
}

void write_panel(std::ofstream& gp, const Plot& p, const fs::path& dir, std::size_t index,
                 std::vector<CleanupEntry>& entries) {
  const auto [xlabel, fx] = axis(p.xlabel, p.xunit, largest(p, 0));
  const auto [ylabel, fy] = axis(p.ylabel, p.yunit, std::max(largest(p, 1), largest(p, 2)));
  gp << "set title " << quoted(p.title) << "\nset xlabel " << quoted(xlabel) << "\nset ylabel " << quoted(ylabel)
     << "\n"
     << (p.logx ? "set logscale x\n" : "unset logscale x\n") << (p.logy ? "set logscale y\n" : "unset logscale y\n");
  for (const auto& e : p.extra) gp << e << "\n";
  gp << "plot ";
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const fs::path data = dir / ("p" + std::to_string(index) + "_" + std::to_string(s) + ".dat");
    std::ofstream d = create(data, entries);
    d.precision(17);
    for (const auto& row : p.series[s].rows) {
      for (std::size_t c = 0; c < row.size(); ++c) d << row[c] / (c == 0 ? fx : fy) << ' ';  // x y [yerr]
      d << '\n';
    }
    gp << (s ? ", " : "") << quoted(data.string()) << " with " << p.series[s].style << " title "
       << quoted(p.series[s].title) << " noenhanced";
  }
  gp << "\nunset label\nunset arrow\n";
}
void write_script(const std::vector<Plot>& panels, const std::string& term, const std::string& title,
                  const std::string& output, const fs::path& dir, std::vector<CleanupEntry>& entries) {
  std::ofstream gp = create(dir / "plot.gp", entries);
  gp << term << "\nset output " << quoted(output) << "\nset grid\nset key outside right top\n";
  const bool multiplot = panels.size() > 1 || !title.empty();  // the multiplot title heads the figure
  if (multiplot)
    gp << "set multiplot layout " << panels.size() << ",1"
       << (title.empty() ? "" : " title " + title_string(title) + " noenhanced") << "\n";
  for (std::size_t i = 0; i < panels.size(); ++i) write_panel(gp, panels[i], dir, i, entries);
  if (multiplot) gp << "unset multiplot\n";
  gp << "unset output\n";
  if (!gp.flush()) throw std::runtime_error("cannot write the gnuplot script in " + dir.string());
}
}  // namespace

// Data and script go to a private directory (mkdtemp, mode 0700), never to a predictable name in
// /tmp; gnuplot renders into a temporary made with O_EXCL (mkstemp) next to the target, which is
// renamed onto it on success. Everything temporary is removed on every path, signals included.
void check_plot_file(const std::string& file) {
  if (!supported(file)) throw std::invalid_argument("--plot: file must end in .svg or .png, got " + file);
}

void render(const std::vector<Plot>& panels, const std::string& file, const std::string& title) {
  const std::string term = terminal(file, panels.size());
  if (check_target(file, "--plot")) throw InputError("--plot", "\"" + file + "\" is a device; give a file name");
  if (!gnuplot_available()) throw std::runtime_error("--plot needs gnuplot (apt-get install gnuplot-nox)");
  TempDir dir = make_temp_dir((fs::temp_directory_path() / "ludingcal-plot-XXXXXX").string());
  std::vector<CleanupEntry> entries;
  const fs::path target(file);
  TempFile tmp = make_temp_file((target.parent_path() / ("." + target.filename().string() + ".XXXXXX")).string());
  ::close(tmp.fd);  // gnuplot opens it by name (it exists: nobody else can create it meanwhile)
  auto clean = [&] {
    std::error_code ec;
    if (!tmp.path.empty()) fs::remove(tmp.path, ec);
    fs::remove_all(dir.path, ec);
  };
  try {
    write_script(panels, term, title, tmp.path, dir.path, entries);
    entries.emplace_back((fs::path(dir.path) / "err.txt").string(), false);
    const std::string err = (fs::path(dir.path) / "err.txt").string();
    const int rc = std::system(("gnuplot " + quoted(dir.path + "/plot.gp") + " 2>" + quoted(err)).c_str());
    std::error_code ec;
    if (rc != 0 || fs::file_size(tmp.path, ec) == 0) {
      std::ifstream in(err);
      throw std::runtime_error("gnuplot failed: " + std::string(std::istreambuf_iterator<char>(in), {}));
    }
    if (::rename(tmp.path.c_str(), file.c_str()) != 0)
      throw std::runtime_error("cannot create " + file + ": " + std::strerror(errno));
  } catch (...) {
    clean();
    throw;
  }
  tmp.path.clear();
  clean();
}

}  // namespace luding::io
