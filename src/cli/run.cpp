#include "run.hpp"

#include <iostream>

#include "app/runs.hpp"
#include "io/json_read.hpp"

namespace luding::cli {

namespace {
app::Hooks hooks(const OutputOptions& out) {
  app::Hooks h;
  if (!out.quiet)
    h.note = [](const std::string& line) { std::cerr << line << (line.ends_with('\n') ? "" : "\n"); };
  auto shown = std::make_shared<std::size_t>(0);
  h.progress = [out, shown](std::size_t done, std::size_t total) {
    progress(out, "sweep: collisions", done, total, *shown);
  };
  h.fit_progress = fit_progress(out);
  h.fit_done = fit_done(out);
  return h;
}

// The reply onto -o or stdout: its text (export, params, check, collide --csv) or its document.
void write(const OutputOptions& out, const app::Reply& reply) {
  emit(out, reply.text.empty() && !reply.doc.is_null() ? dump(reply.doc) : reply.text);
}
}  // namespace

int run(const app::Command& row, const std::string& input, app::Values values, const OutputOptions& out) {
  app::Reply reply;
  const int rc = guarded([&] {
    check_output_options(out);
    app::Request r;
    r.values = std::move(values);
    r.hooks = hooks(out);
    r.csv = out.csv;
    r.plot = out.plot;
    if (row.input.kind == app::InputKind::document) {
      r.source = input;
      r.doc = app::in_source(r, [&] { return io::read_json_file(input); });
    } else {
      r.path = input;
    }
    if (!row.streams) {
      reply = row.run(r);
      write(out, reply);
      return;
    }
    io::Output stream = open_output(out);  // a file appears (rename) only when complete
    r.stream = &stream;
    reply = row.run(r);
    stream.commit();
  });
  if (rc != 0 || !reply.failed) return rc;
  if (!reply.failure.empty()) std::cerr << "ludingcal: " << reply.failure << "\n";
  return 1;
}

}  // namespace luding::cli
