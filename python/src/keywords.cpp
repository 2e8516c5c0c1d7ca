#include "keywords.hpp"

#include <algorithm>
#include <cmath>

#include "io/error.hpp"
#include "io/text.hpp"

namespace py = pybind11;

namespace luding::python {

namespace {
// An integer as the CLI reads its option: a Python int (or NumPy integer, not a bool) in [lo, hi];
// 2**32 + 1 is refused like 300, never wrapped.
long long integer(const app::Option& o, py::handle h) {
  const std::string name = o.py_name();
  if (PyBool_Check(h.ptr()) || !PyIndex_Check(h.ptr()))
    throw io::InputError(name, app::range_message(o, "a " + io::printable(Py_TYPE(h.ptr())->tp_name, 80)));
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(h.ptr()));
  if (!index) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow == 0 && !(v == -1 && PyErr_Occurred()) && v >= o.lo && v <= o.hi) return v;
  PyErr_Clear();
  throw io::InputError(name, app::range_message(o, io::printable(py::str(index), 40)));
}

std::string kind_error(const char* what, py::handle h) {
  return std::string("must be ") + what + ", got a " + io::printable(Py_TYPE(h.ptr())->tp_name, 80);
}
}  // namespace

std::optional<nlohmann::json> keyword_value(const app::Option& o, py::handle h) {
  if (h.is_none()) return std::nullopt;
  const std::string name = o.py_name();
  switch (o.kind) {
    case app::OptionKind::integer:
      return nlohmann::json(integer(o, h));
    case app::OptionKind::real: {
      if (PyBool_Check(h.ptr()) || !(PyFloat_Check(h.ptr()) || PyIndex_Check(h.ptr())))
        throw io::InputError(name, kind_error("a number", h));
      const double x = py::cast<double>(h);
      if (!std::isfinite(x)) throw io::InputError(name, "must be finite, got " + io::printable(py::str(h), 40));
      return nlohmann::json(x);
    }
    case app::OptionKind::text:
    case app::OptionKind::choice:
      if (!PyUnicode_Check(h.ptr())) throw io::InputError(name, kind_error("a str", h));
      return nlohmann::json(py::cast<std::string>(h));
    case app::OptionKind::flag:
    case app::OptionKind::toggle:
      if (!PyBool_Check(h.ptr())) throw io::InputError(name, kind_error("True or False", h));
      return nlohmann::json(h.ptr() == Py_True);
  }
  return std::nullopt;
}

app::Values keywords(const app::Command& row, const py::args& args, const py::kwargs& kwargs) {
  std::vector<const app::Option*> positional;
  for (const app::Option& o : row.options)
    if (app::shows(o.surface, app::Surface::python) && o.python_positional) positional.push_back(&o);
  const std::size_t first = row.input.kind == app::InputKind::none ? 0 : 1;
  if (args.size() > first + positional.size())
    throw py::type_error(row.name + "() takes at most " + std::to_string(first + positional.size()) +
                         " positional arguments (" + std::to_string(args.size()) + " given)");
  app::Values v;
  std::vector<std::string> given;
  for (std::size_t i = first; i < args.size(); ++i) {
    const app::Option& o = *positional[i - first];
    if (auto x = keyword_value(o, args[i])) v.set(o.key, *x);
    given.push_back(o.py_name());
  }
  for (const auto& [k, value] : kwargs) {
    const std::string key = py::cast<std::string>(k);
    const app::Option* o = nullptr;
    for (const app::Option& c : row.options)
      if (app::shows(c.surface, app::Surface::python) && c.py_name() == key) o = &c;
    if (!o) throw py::type_error(row.name + "() got an unexpected keyword argument '" + key + "'");
    if (std::find(given.begin(), given.end(), key) != given.end())
      throw py::type_error(row.name + "() got multiple values for argument '" + key + "'");
    if (auto x = keyword_value(*o, value)) v.set(o->key, *x);
  }
  for (const app::Option& o : row.options)
    if (app::shows(o.surface, app::Surface::python) && o.required && !v.has(o.key))
      throw py::type_error(row.name + "() missing required argument '" + o.py_name() + "'");
  return v;
}

std::string docstring(const app::Command& row) {
  std::string sig = row.name + "(";
  std::string sep;
  if (row.input.kind != app::InputKind::none) {
    sig += row.input.python_name.empty() ? row.input.name : row.input.python_name;
    sep = ", ";
  }
  bool star = false;
  std::string lines;
  for (const app::Option& o : row.options) {
    if (!app::shows(o.surface, app::Surface::python)) continue;
    if (!o.python_positional && !star) sig += sep + "*", star = true, sep = ", ";
    std::string fallback = o.kind == app::OptionKind::flag ? "False" : "None";
    if (o.fallback && o.kind == app::OptionKind::integer) fallback = std::to_string(static_cast<long long>(*o.fallback));
    sig += sep + o.py_name() + (o.required ? "" : "=" + fallback);
    sep = ", ";
    lines += "\n  " + o.py_name() + ": " + o.help;
    if (o.kind == app::OptionKind::integer) lines += " (an integer in [" + std::to_string(o.lo) + ", " + std::to_string(o.hi) + "])";
  }
  return sig + ")\n--\n\n" + row.summary + " (ludingcal " + row.name + ")." + (lines.empty() ? "" : "\n" + lines);
}

}  // namespace luding::python
