#include "plot.hpp"

#include "error.hpp"
#include "output.hpp"
#include "text.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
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
// The names gnuplot sees: fixed basenames inside the private directory it runs in (cwd), so
// no name or text of the user (file, directory, $TMPDIR) ever reaches the script or a shell.
constexpr const char* kScript = "plot.gp";
constexpr const char* kFigure = "figure";
constexpr const char* kErrors = "err.txt";

bool supported(const std::string& file) {
  const std::string ext = fs::path(file).extension().string();
  return ext == ".svg" || ext == ".png";
}

std::string terminal(const std::string& file, std::size_t panels) {
  const std::string ext = fs::path(file).extension().string();
  const std::string size = std::to_string(900) + "," + std::to_string(560 * panels);
  if (ext == ".svg") return "set terminal svg size " + size + " dynamic enhanced font 'Helvetica,13'";
  if (ext == ".png") return "set terminal pngcairo size " + size + " enhanced font 'Helvetica,11'";
  throw std::runtime_error("--plot: file must end in .svg or .png, got " + printable(file));
}

// A single-quoted gnuplot string: '' is its only escape and a line break ends the command, so
// every control byte becomes a space (no text can start a new gnuplot command).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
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
    if (c == ' ' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      flush();  // a line break or any control byte: a word boundary, never a raw byte in the script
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
  if (!out) throw std::runtime_error("cannot write " + printable(file.string()));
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
    const std::string data = "p" + std::to_string(index) + "_" + std::to_string(s) + ".dat";  // a name we made
    std::ofstream d = create(dir / data, entries);
    d.precision(17);
    for (const auto& row : p.series[s].rows) {
      for (std::size_t c = 0; c < row.size(); ++c) d << row[c] / (c == 0 ? fx : fy) << ' ';  // x y [yerr]
      d << '\n';
    }
    gp << (s ? ", " : "") << quoted(data) << " with " << p.series[s].style << " title "
       << quoted(p.series[s].title) << " noenhanced";
  }
  gp << "\nunset label\nunset arrow\n";
}
void write_script(const std::vector<Plot>& panels, const std::string& term, const std::string& title,
                  const fs::path& dir, std::vector<CleanupEntry>& entries) {
  std::ofstream gp = create(dir / kScript, entries);
  gp << term << "\nset output " << quoted(kFigure) << "\nset grid\nset key outside right top\n";
  const bool multiplot = panels.size() > 1 || !title.empty();  // the multiplot title heads the figure
  if (multiplot)
    gp << "set multiplot layout " << panels.size() << ",1"
       << (title.empty() ? "" : " title " + title_string(title) + " noenhanced") << "\n";
  for (std::size_t i = 0; i < panels.size(); ++i) write_panel(gp, panels[i], dir, i, entries);
  if (multiplot) gp << "unset multiplot\n";
  gp << "unset output\n";
  if (!gp.flush()) throw std::runtime_error("cannot write the gnuplot script in " + dir.string());
}


// The private directory (mkdtemp, 0700) and every file in it, removed on every path: destructor
// (exceptions included) and signal handler (registered entries).
class ScratchDir {
 public:
  ScratchDir() : dir_(make_temp_dir((fs::temp_directory_path() / "ludingcal-plot-XXXXXX").string())) {
    for (const char* f : {kFigure, kErrors}) entries.emplace_back(path(f), false);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(dir_.path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string path(const char* name) const { return (fs::path(dir_.path) / name).string(); }
  const std::string& dir() const { return dir_.path; }
  std::vector<CleanupEntry> entries;

 private:
  TempDir dir_;
};

// gnuplot plot.gp, run inside `dir` with stdout and stderr into err.txt: no shell, no user text
// in argv. Returns the wait status; throws when gnuplot cannot be started.
int run_gnuplot(const std::string& dir) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, kErrors, O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  char* argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(kScript), nullptr};
  pid_t pid = -1;
  const int err = posix_spawnp(&pid, "gnuplot", &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error(std::string("--plot needs gnuplot (apt-get install gnuplot-nox): ") + std::strerror(err));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waiting for gnuplot: ") + std::strerror(errno));
  return status;
}

std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

void check_plot_file(const std::string& file) {
  if (!supported(file)) throw std::invalid_argument("--plot: file must end in .svg or .png, got " + printable(file));
}

// Data and script go to a private directory; gnuplot renders there under a fixed name, and the
// figure is then written to the target through Output (io/output.hpp: atomic, fsync'ed), so the
// target is untouched on every failure and nothing temporary survives.
void render(const std::vector<Plot>& panels, const std::string& file, const std::string& title) {
  const std::string term = terminal(file, panels.size());
  if (check_target(file, "--plot")) throw InputError("--plot", "\"" + printable(file) + "\" is a device; give a file name");
  if (!gnuplot_available()) throw std::runtime_error("--plot needs gnuplot (apt-get install gnuplot-nox)");
  ScratchDir scratch;
  write_script(panels, term, title, scratch.dir(), scratch.entries);
  const int status = run_gnuplot(scratch.dir());
  const std::string figure = slurp(scratch.path(kFigure));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || figure.empty())
    throw std::runtime_error("gnuplot failed: " + slurp(scratch.path(kErrors)));
  Output out(file, "--plot");
  out.write(figure);
  out.commit();
}

}  // namespace luding::io
