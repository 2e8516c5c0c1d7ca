#include "commands.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "io/json_read.hpp"
#include "run.hpp"
#include "io/text.hpp"

namespace luding::cli {

namespace {
// An integer option: a whole number in the row's range, else the table's message (exit 2).
CLI::Validator integer_range(const app::Option& o) {
  return CLI::Validator(
      [o](std::string& s) {
        long long v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        const bool ok = ec == std::errc() && end == s.data() + s.size() && v >= o.lo && v <= o.hi;
        return ok ? std::string() : app::range_message(o, io::printable(s, 40));
      },
      "[" + std::to_string(o.lo) + ", " + std::to_string(o.hi) + "]");
}

void add_option(CLI::App& cmd, const app::Option& o, Slot& slot) {
  CLI::Option* opt = nullptr;
  switch (o.kind) {
    case app::OptionKind::integer:
      opt = cmd.add_option(o.cli_name(), slot.integer, o.help)->check(integer_range(o));
      break;
    case app::OptionKind::real:
      opt = cmd.add_option(o.cli_name(), slot.real, o.help);
      break;
    case app::OptionKind::text:
      opt = cmd.add_option(o.cli_name(), slot.text, o.help);
      break;
    case app::OptionKind::choice:
      opt = cmd.add_option(o.cli_name(), slot.text, o.help)->check(CLI::IsMember(o.choices()));
      break;
    case app::OptionKind::toggle:
      opt = cmd.add_option(o.cli_name(), slot.text, o.help)->check(CLI::IsMember({"on", "off"}));
      break;
    case app::OptionKind::flag:
      opt = cmd.add_flag(o.cli_name(), slot.flag, o.help);
      break;
  }
  if (o.required) opt->required();
  if (o.fallback) {  // shown in --help; the run takes it from the row when the option is not given
    char text[32];
    std::snprintf(text, sizeof text, "%g", *o.fallback);
    opt->default_str(text);
  }
}

void add_input(CLI::App& cmd, const app::Input& in, std::string& into) {
  if (in.kind == app::InputKind::none) return;
  CLI::Option* opt = cmd.add_option(in.name, into, in.help);
  into = in.fallback;
  if (in.kind == app::InputKind::directory) return;  // checked by the command, naming it
  opt->check(CLI::ExistingFile);
  if (in.required) opt->required();
}

// The parsed options as the row's Values (only those given).
app::Values values(const Subcommand& s) {
  app::Values v;
  for (const app::Option& o : s.row->options) {
    if (!app::shows(o.surface, app::Surface::cli)) continue;
    const Slot& slot = s.slots.at(o.key);
    if (slot.integer) v.set(o.key, *slot.integer);
    if (slot.real) v.set(o.key, *slot.real);
    if (slot.text) v.set(o.key, o.kind == app::OptionKind::toggle ? nlohmann::json(*slot.text == "on") : nlohmann::json(*slot.text));
    if (slot.flag) v.set(o.key, true);
  }
  return v;
}
}  // namespace

void setup_all(CLI::App& app, Commands& c) {
  for (const app::Command& row : app::commands()) {
    if (!app::shows(row.surface, app::Surface::cli)) continue;
    auto s = std::make_unique<Subcommand>();
    s->row = &row;
    s->app = app.add_subcommand(row.name, row.summary);
    add_input(*s->app, row.input, s->input);
    for (const app::Option& o : row.options)
      if (app::shows(o.surface, app::Surface::cli)) add_option(*s->app, o, s->slots[o.key]);
    if (row.output) add_output_options(*s->app, s->out, row.csv, row.plot);
    if (!row.footer.empty()) s->app->footer(row.footer);
    c.all.push_back(std::move(s));
  }
}

std::string unknown_command(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::vector<std::string> names;
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  const std::string word = argv[1];
  if (std::find(names.begin(), names.end(), word) != names.end()) return "";
  const std::string hint = io::closest(word, names);
  return "unknown command \"" + word + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
         "; the commands are " + list;
}

int run_selected(const Commands& c) {
  for (const auto& s : c.all)
    if (s->app->parsed()) return run(*s->row, s->input, values(*s), s->out);
  return 2;
}

}  // namespace luding::cli
