// The command table (src/app/command.hpp, table.cpp): well-formed rows, options given as JSON
// (a reference file's "options") checked by the rows' own kinds and ranges, and the runs.
#include <catch2/catch.hpp>
#include <set>

#include "app/command.hpp"
#include "app/runs.hpp"
#include "io/error.hpp"
#include "io/json_read.hpp"

using namespace luding;
using nlohmann::json;
using Catch::Matchers::Contains;

namespace {
std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
const std::string kCases = LUDINGCAL_CASES_DIR;
}  // namespace

TEST_CASE("every row: a unique name, a run, options with help, integer ranges not empty", "[app][table]") {
  std::set<std::string> names;
  for (const app::Command& c : app::commands()) {
    INFO(c.name);
    CHECK(names.insert(c.name).second);
    CHECK(c.run != nullptr);
    CHECK(!c.summary.empty());
    std::set<std::string> keys;
    bool keyword_seen = false;  // Python: the positional options come before the keyword-only ones
    for (const app::Option& o : c.options) {
      INFO(o.key);
      CHECK(keys.insert(o.key).second);
      CHECK(!o.help.empty());
      if (o.kind == app::OptionKind::integer) CHECK(o.lo <= o.hi);
      if (o.kind == app::OptionKind::choice) CHECK((o.choices && !o.choices().empty()));
      CHECK(!(o.required && o.kind == app::OptionKind::flag));
      if (!app::shows(o.surface, app::Surface::python)) continue;
      if (!o.python_positional) keyword_seen = true;
      CHECK(!(o.python_positional && keyword_seen));
    }
  }
  CHECK(names == std::set<std::string>{"curve", "collide", "sweep", "fit", "synth", "check", "params", "export", "verify"});
  CHECK_THROWS_AS(app::command("nope"), std::out_of_range);
}

TEST_CASE("options as JSON: unknown keys, kinds and ranges refused naming the key", "[app][table]") {
  const app::Command& curve = app::command("curve");
  CHECK_THAT(message_of([&] { app::values_from_json(curve, json{{"point", 3}}, "r.options"); }),
             Contains("r.options.point") && Contains("did you mean \"points\""));
  CHECK_THAT(message_of([&] { app::values_from_json(curve, json{{"points", -1}}, "r.options"); }),
             Contains("r.options.points: must be an integer in [0, 100000], got -1"));
  CHECK_THAT(message_of([&] { app::values_from_json(curve, json{{"points", 2.5}}, "r.options"); }),
             Contains("must be an integer"));
  CHECK_THAT(message_of([&] { app::values_from_json(curve, json::array(), "r.options"); }),
             Contains("r.options: must be an object"));
  const app::Values v = app::values_from_json(curve, json{{"points", 7}}, "r.options");
  CHECK(v.integer("points") == 7);
  CHECK(!v.integer("other"));
  // the Python-only `trajectory` of collide is not a command-line option, so not a file's either
  CHECK_THAT(message_of([&] { app::values_from_json(app::command("collide"), json{{"trajectory", true}}, "o"); }),
             Contains("o.trajectory"));
  CHECK(app::values_from_json(app::command("collide"), json{{"method", "rk8pd"}}, "o").text("method") == "rk8pd");
}

TEST_CASE("the shared options are the rows' own (Python restitution reads them)", "[app][table]") {
  const app::Option& threads = app::shared_option("threads");
  const app::Option* in_sweep = app::command("sweep").option("threads");
  REQUIRE(in_sweep);
  CHECK(threads.lo == in_sweep->lo);
  CHECK(threads.hi == in_sweep->hi);
  CHECK(app::range_message(threads, "300") == "must be an integer in [0, 256] (0 or None: all cores), got 300");
  CHECK(app::shared_option("method").kind == app::OptionKind::text);
}

TEST_CASE("a run streamed into an output and a run into a document give the same result", "[app][run]") {
  app::Request r;
  r.doc = io::read_json_file(kCases + "/sweep-sticking.json");
  r.values.set("threads", 1);
  const app::Reply in_memory = app::command("sweep").run(r);
  std::string text;
  io::Output out = io::Output::in_memory(text);
  r.stream = &out;
  const app::Reply streamed = app::command("sweep").run(r);
  out.commit();
  CHECK(streamed.doc.is_null());
  json a = in_memory.doc, b = json::parse(text);
  a.erase("timing"), b.erase("timing");
  CHECK(a == b);
  CHECK(a.at("points").size() == 41);
}

TEST_CASE("a file's input errors name the file; the options name themselves", "[app][run]") {
  app::Request r;
  r.doc = json{{"bodies", 1}};
  r.source = "my-case.json";
  CHECK_THAT(message_of([&] { app::command("collide").run(r); }), Contains("bodies") && Contains("(in my-case.json)"));
  r.doc = io::read_json_file(kCases + "/collide-adhesive.json");
  r.values.set("method", "nonsense");
  const std::string m = message_of([&] { app::command("collide").run(r); });
  CHECK_THAT(m, Contains("nonsense"));
  CHECK_THAT(m, !Contains("my-case.json"));
}

TEST_CASE("collide --csv: the reply's text is the trajectory", "[app][run]") {
  app::Request r;
  r.doc = io::read_json_file(kCases + "/collide-adhesive.json");
  r.csv = true;
  const app::Reply reply = app::command("collide").run(r);
  CHECK_THAT(reply.text, Contains("branch"));
  CHECK(reply.collision.trajectory.size() > 10);
  CHECK(reply.doc.at("restitution").get<double>() > 0.0);
}
