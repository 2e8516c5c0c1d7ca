// ludingcal._core: the rows of the command table (app/command.hpp) as functions on Python dicts
// (docs/python.md). Thin: each function is one row's run, its keywords the row's options with
// their ranges; restitution() is the NumPy fast path over the same rows' shared options.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <deque>

#include "app/command.hpp"
#include "app/restitution.hpp"
#include "arrays.hpp"
#include "convert.hpp"
#include "document.hpp"
#include "interrupt.hpp"
#include "io/error.hpp"
#include "keywords.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace luding::python::bind {
namespace {

// Result document as a dict, with its dense columns under "arrays".
py::dict with_arrays(const nlohmann::json& doc, py::dict arrays) {
  py::dict d = to_python(doc);
  d["arrays"] = std::move(arrays);
  return d;
}

// The reply as Python sees it: the text of export, else the document (with arrays where the
// command has dense parts).
py::object result(const app::Command& row, const app::Reply& reply, bool trajectory) {
  if (reply.doc.is_null()) return py::str(reply.text);
  if (row.name == "curve") return with_arrays(reply.doc, curve_arrays(reply.curve));
  if (row.name == "sweep") return with_arrays(reply.doc, sweep_arrays(reply.doc));
  if (row.name == "collide" && trajectory) return with_arrays(reply.doc, collision_arrays(reply.collision));
  return to_python(reply.doc);
}

// One call of a row: the document (a dict or a file name), the keywords, the run (without the
// GIL for long runs, Ctrl-C polled through the hooks).
py::object call(const app::Command& row, const py::args& args, const py::kwargs& kwargs) {
  if (row.input.kind != app::InputKind::none && args.size() == 0)
    throw py::type_error(row.name + "() missing required argument '" +
                         (row.input.python_name.empty() ? row.input.name : row.input.python_name) + "'");
  app::Request r;
  r.values = keywords(row, args, kwargs);
  if (row.input.kind != app::InputKind::none) {
    Document d = document(args[0]);
    r.doc = std::move(d.json);
    r.source = d.file;
  }
  const bool trajectory = r.values.flag("trajectory");
  r.keep_dense = row.name == "curve" || trajectory;
  if (!row.long_running) return result(row, row.run(r), trajectory);
  Interrupt stop;
  r.hooks.progress = [&](std::size_t, std::size_t) { stop.poll(); };  // as chunks of points finish
  r.hooks.fit_progress = [&](long) { return std::function<void(const fit::Progress&)>([&](const fit::Progress&) { stop.poll(); }); };
  const app::Reply reply = stop.run([&] { return row.run(r); });
  return result(row, reply, trajectory);
}

py::array_t<double> restitution(py::handle c, py::array_t<double, py::array::c_style | py::array::forcecast> v,
                                py::handle threads, py::handle method, py::handle rel_tol, py::handle abs_tol) {
  app::Request r;
  const std::pair<const char*, py::handle> given[] = {
      {"threads", threads}, {"method", method}, {"rel_tol", rel_tol}, {"abs_tol", abs_tol}};
  for (const auto& [key, h] : given)  // the rows' own options and ranges
    if (auto x = keyword_value(app::shared_option(key), h)) r.values.set(key, *x);
  Document d = document(c);
  r.doc = std::move(d.json);
  r.source = d.file;
  if (v.ndim() != 1)
    throw std::invalid_argument("velocities: must be one-dimensional, got " + std::to_string(v.ndim()) + " dimensions");
  std::vector<double> in(v.data(), v.data() + v.size());
  for (std::size_t i = 0; i < in.size(); ++i)  // JSON cannot hold them, so io/ would show them as null
    if (!std::isfinite(in[i]))
      throw io::InputError("velocities[" + std::to_string(i) + "]",
                           std::string("must be finite, got ") + (in[i] != in[i] ? "nan" : in[i] > 0 ? "inf" : "-inf"));
  Interrupt stop;  // released GIL; restitution has no progress hook, it returns in ~µs per velocity
  const std::vector<double> e = stop.run([&] { return app::restitution(r, in); });
  return py::array_t<double>(py::ssize_t(e.size()), e.data());
}

}  // namespace
}  // namespace luding::python::bind

PYBIND11_MODULE(_core, m) {
  namespace lp = luding::python;
  namespace app = luding::app;
  m.doc() =
      "ludingcal: the Luding (2008) adhesive elasto-plastic contact law - exact curves, collisions, "
      "sweeps, calibration (docs/python.md)";
  m.attr("__version__") = LUDINGCAL_VERSION;
  lp::register_errors(m);
  static std::deque<std::string> docs;  // the docstrings live as long as the module
  {
    py::options options;
    options.disable_function_signatures();  // each docstring starts with the row's own signature
    for (const app::Command& row : app::commands()) {
      if (!app::shows(row.surface, app::Surface::python)) continue;
      docs.push_back(lp::docstring(row));
      m.def(
          row.name.c_str(), [&row](py::args a, py::kwargs k) { return lp::bind::call(row, a, k); }, docs.back().c_str());
    }
    m.def("restitution", &lp::bind::restitution, "case"_a, "velocities"_a, py::kw_only(), "threads"_a = py::none(),
          "method"_a = py::none(), "rel_tol"_a = py::none(), "abs_tol"_a = py::none(),
          "restitution(case, velocities, *, threads=None, method=None, rel_tol=None, abs_tol=None)\n--\n\n"
          "Normal restitution at each velocity (NumPy float64 in and out), without JSON results.");
  }
  m.def(
      "_echo", [](py::handle doc) { return lp::to_python(lp::to_json(doc)); },
      "The document through the JSON conversion and back (tests, benchmarks).");
  m.def(
      "commands",
      [] {
        py::list rows;
        for (const app::Command& row : app::commands()) {
          py::list options;
          for (const app::Option& o : row.options)
            options.append(py::dict("key"_a = o.key, "python"_a = app::shows(o.surface, app::Surface::python)
                                                                     ? py::object(py::str(o.py_name())) : py::none(),
                                    "cli"_a = app::shows(o.surface, app::Surface::cli) ? py::object(py::str(o.cli_name()))
                                                                                        : py::none(),
                                    "help"_a = o.help,
                                    "range"_a = o.kind == app::OptionKind::integer ? py::object(py::make_tuple(o.lo, o.hi))
                                                                                    : py::none()));
          rows.append(py::dict("name"_a = row.name, "summary"_a = row.summary, "options"_a = options,
                               "python"_a = app::shows(row.surface, app::Surface::python)));
        }
        return rows;
      },
      "The command table both the CLI and this module are built from: name, summary, options (key, "
      "Python keyword, CLI option, help, integer range).");
}
