#pragma once
// The commands of ludingcal as one table (docs/architecture.md "Commands"): each row has its name,
// what its input is and what the case must hold, its options with their ranges, and run(request)
// → reply. The command line (cli/, CLI11) and the Python module (python/src) both loop over this
// table, so an option and its range are declared once, here; `check` replays reference files
// through the same rows. Nothing here prints or exits: progress and notes go through the hooks.
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/curve.hpp"
#include "engine/sweep.hpp"
#include "fit/fit.hpp"
#include "io/case.hpp"
#include "io/output.hpp"
#include "model/collision.hpp"

namespace luding::app {

enum class OptionKind {
  integer,  // a whole number in [lo, hi]
  real,     // a number (its range is checked where it is read, naming the key)
  text,     // a string (checked where it is read)
  choice,   // one of choices()
  flag,     // present or not (Python: a bool)
  toggle,   // "on" / "off" on the command line, a bool in Python
};

// Which front ends show an option (the output options -o, --csv, --plot, -q are the command line's).
enum class Surface : unsigned { cli = 1, python = 2, both = 3 };
constexpr bool shows(Surface s, Surface front) { return (unsigned(s) & unsigned(front)) != 0; }

struct Option {
  std::string key = {};  // Python keyword; the command line's --key with '_' → '-' unless `flag_name`
  OptionKind kind = {};
  std::string help = {};
  long long lo = std::numeric_limits<long long>::min(), hi = std::numeric_limits<long long>::max();  // integer
  std::string range_note = {};           // after the range in messages, e.g. " (or None: all cores)"
  Surface surface = Surface::both;
  const std::vector<std::string>& (*choices)() = nullptr;  // choice
  std::string flag_name = {};            // the command line's spelling when not --key ("-v,--verbose")
  std::string python_name = {};          // the Python keyword when not key
  bool python_positional = false;   // also taken by position in Python, after the document
  bool required = false;
  std::optional<double> fallback = {};   // the value when not given (integer / real)

  std::string cli_name() const;     // "--max-evaluations"
  std::string py_name() const { return python_name.empty() ? key : python_name; }
};

// What a request gives for the options: key → JSON value (integer, number, string or bool).
class Values {
 public:
  void set(const std::string& key, nlohmann::json v) { v_[key] = std::move(v); }
  bool has(const std::string& key) const { return v_.count(key) != 0; }
  std::optional<long long> integer(const std::string& key) const;
  std::optional<double> real(const std::string& key) const;
  std::optional<std::string> text(const std::string& key) const;
  bool flag(const std::string& key) const;
  std::optional<bool> toggle(const std::string& key) const;

 private:
  std::map<std::string, nlohmann::json> v_;
};

// How a long run reports while it works; each hook may be empty. The Python module's poll may
// throw (Ctrl-C), which stops the run.
struct Hooks {
  std::function<void(std::size_t done, std::size_t total)> progress;                  // sweep chunks
  std::function<std::function<void(const fit::Progress&)>(long budget)> fit_progress;  // one per fit
  std::function<void(const fit::FitResult&, const std::string& pair)> fit_done;       // a fit's summary
  std::function<void(const std::string& line)> note;  // a line for the user (warnings, shifts, pairs)
};

// The input of a command: the document (a CASE, TARGET, SPEC or result) and where it came from.
enum class InputKind { none, document, directory, file };
struct Input {
  InputKind kind = InputKind::none;
  std::string name = {};  // "case", "target", ... (the positional argument and the Python parameter)
  std::string help = {};
  bool required = true;
  std::string fallback = {};  // a directory when none is given
  std::string python_name = {};  // the Python parameter when not `name`
};

struct Request {
  nlohmann::json doc;   // the input document (InputKind::document)
  std::string source;   // its file ("" for a Python dict): input errors end with " (in SOURCE)"
  std::string path;     // the directory or file (InputKind::directory / file)
  Values values;
  Hooks hooks;
  io::Output* stream = nullptr;  // streamed commands write their result here (else reply.doc)
  bool csv = false;              // CSV instead of JSON (commands with `csv`)
  std::string plot;              // draw a plot into this file (commands with `plot`)
  bool keep_dense = false;       // fill reply.collision (with its trajectory) / reply.curve
};

struct Reply {
  nlohmann::json doc;  // the result document (null when streamed or when `text` is the result)
  std::string text;    // the result as text (export, params, collide --csv)
  model::CollisionResult collision;  // collide, with keep_dense
  engine::Curve curve;               // curve, with keep_dense
  int failed = 0;          // 1: the run completed but says "failed" (check mismatches, verify beyond tolerance)
  std::string failure;     // its message (exit 1)
};

struct Command {
  std::string name = {};
  std::string summary = {};
  Input input = {};
  std::vector<Option> options = {};
  Surface surface = Surface::both;
  bool csv = false, plot = false, output = true;  // which output options the command line adds
  bool streams = false;    // writes into Request::stream as it computes (curve, sweep)
  bool long_running = false;  // the Python module releases the GIL and polls for Ctrl-C
  std::string footer = {};
  Reply (*run)(const Request&) = nullptr;

  const Option* option(std::string_view key) const;
};

// The table, in the order of `ludingcal --help`.
const std::vector<Command>& commands();
const Command& command(std::string_view name);  // std::out_of_range for a name not in the table
// One option row shared by several commands (the Python restitution() reads "threads", "method").
const Option& shared_option(std::string_view key);

// Options given as a JSON object (a reference file's "options"): each key a command-line option of
// `c`, each value of its kind and range; io::InputError naming `path`.KEY otherwise.
Values values_from_json(const Command& c, const nlohmann::json& options, const std::string& path);
// The message for an integer outside its range: "must be an integer in [lo, hi]NOTE, got X".
std::string range_message(const Option& o, const std::string& got);

}  // namespace luding::app
