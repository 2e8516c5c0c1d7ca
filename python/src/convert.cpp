#include "convert.hpp"

#include <cmath>
#include <string_view>

#include "io/error.hpp"
#include "io/json_read.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace luding::python {

namespace {

// Nesting guard: a self-containing list would otherwise recurse until the stack overflows.
constexpr int kMaxDepth = 64;

// Where a value sits, kept as a chain on the stack and spelled out only for an error message.
struct Crumb {
  const Crumb* parent;
  std::string_view key;  // object member, or empty for an array element
  std::size_t index;
};

std::string spell(const Crumb* c) {
  if (!c) return "";
  const std::string up = spell(c->parent);
  return c->key.empty() ? io::join_path(up, c->index) : io::join_path(up, std::string(c->key));
}

[[noreturn]] void refuse(const Crumb* at, const std::string& why) {
  const std::string path = spell(at);
  throw io::InputError(path.empty() ? "(top level)" : path, why);
}

std::string type_name(py::handle h) { return py::str(py::type::handle_of(h).attr("__name__")); }

json convert(py::handle h, const Crumb* at, int depth);

json from_mapping(py::handle h, const Crumb* at, int depth) {
  json out = json::object();
  PyObject *key = nullptr, *value = nullptr;
  Py_ssize_t pos = 0;
  while (PyDict_Next(h.ptr(), &pos, &key, &value)) {
    if (!PyUnicode_Check(key)) refuse(at, "keys must be strings, got " + std::string(py::repr(key)));
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(key, &size);
    if (!text) throw py::error_already_set();
    const Crumb here{at, std::string_view(text, std::size_t(size)), 0};
    out[std::string(text, std::size_t(size))] = convert(value, &here, depth + 1);
  }
  return out;
}

json from_sequence(py::handle h, const Crumb* at, int depth) {
  py::sequence seq = py::reinterpret_borrow<py::sequence>(h);
  json out = json::array();
  const std::size_t n = seq.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Crumb here{at, {}, i};
    out.push_back(convert(seq[i], &here, depth + 1));
  }
  return out;
}

json from_number(py::handle h, const Crumb* at) {
  if (PyLong_Check(h.ptr())) {
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(h.ptr(), &overflow);
    if (overflow == 0) return json(v);
    return json(PyLong_AsDouble(h.ptr()));  // as a JSON reader would read 1e30 written as an integer
  }
  const double x = PyFloat_AsDouble(h.ptr());
  if (!std::isfinite(x)) refuse(at, "must be finite, got " + std::string(py::repr(h)));
  return json(x);
}

json convert(py::handle h, const Crumb* at, int depth) {
  if (depth > kMaxDepth) refuse(at, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  PyObject* o = h.ptr();
  if (o == Py_None) return json(nullptr);
  if (PyBool_Check(o)) return json(o == Py_True);
  if (PyLong_Check(o) || PyFloat_Check(o)) return from_number(h, at);
  if (PyUnicode_Check(o)) return json(h.cast<std::string>());
  if (PyDict_Check(o)) return from_mapping(h, at, depth);
  if (PyList_Check(o) || PyTuple_Check(o)) return from_sequence(h, at, depth);
  // NumPy arrays and scalars (and anything else offering tolist() / item()): their Python value.
  for (const char* method : {"tolist", "item"})
    if (py::hasattr(h, method) && !PyType_Check(o)) return convert(h.attr(method)(), at, depth + 1);
  refuse(at, "a " + type_name(h) + " cannot be written as JSON (use dict, list, str, int, float, bool or None)");
}

}  // namespace

json to_json(py::handle value, const std::string& path) {
  if (path.empty()) return convert(value, nullptr, 0);
  const Crumb root{nullptr, path, 0};
  return convert(value, &root, 0);
}

namespace {
// The C API directly (new references, checked): a result has ~100 values and collide() is
// called in Python loops, so the wrappers' extra reference counting shows.
PyObject* checked(PyObject* o) {
  if (!o) throw py::error_already_set();
  return o;
}

PyObject* build(const json& v) {
  switch (v.type()) {
    case json::value_t::null: Py_RETURN_NONE;
    case json::value_t::boolean: return PyBool_FromLong(v.get<bool>());
    case json::value_t::number_integer: return checked(PyLong_FromLongLong(v.get<long long>()));
    case json::value_t::number_unsigned: return checked(PyLong_FromUnsignedLongLong(v.get<unsigned long long>()));
    case json::value_t::number_float: {
      const double x = v.get<double>();
      if (!std::isfinite(x)) Py_RETURN_NONE;  // dump() writes null
      return checked(PyFloat_FromDouble(x));
    }
    case json::value_t::string: {
      const auto& s = v.get_ref<const std::string&>();
      return checked(PyUnicode_FromStringAndSize(s.data(), Py_ssize_t(s.size())));
    }
    case json::value_t::array: {
      py::object out = py::reinterpret_steal<py::object>(checked(PyList_New(Py_ssize_t(v.size()))));
      for (std::size_t i = 0; i < v.size(); ++i) PyList_SET_ITEM(out.ptr(), Py_ssize_t(i), build(v[i]));
      return out.release().ptr();
    }
    case json::value_t::object: {
      py::object out = py::reinterpret_steal<py::object>(checked(PyDict_New()));
      for (auto it = v.begin(); it != v.end(); ++it) {
        const py::object value = py::reinterpret_steal<py::object>(build(it.value()));
        if (PyDict_SetItemString(out.ptr(), it.key().c_str(), value.ptr()) != 0) throw py::error_already_set();
      }
      return out.release().ptr();
    }
    default: Py_RETURN_NONE;  // binary / discarded: never produced by io/
  }
}
}  // namespace

py::object to_python(const json& v) { return py::reinterpret_steal<py::object>(build(v)); }

}  // namespace luding::python
