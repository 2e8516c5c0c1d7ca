#include "convert.hpp"

#include <cmath>
#include <string_view>
#include <vector>

#include "io/error.hpp"
#include "io/json_read.hpp"
#include "io/limits.hpp"
#include "io/text.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace luding::python {

namespace {

// Where a value sits, kept as a chain on the stack and spelled out only for an error message. The
// key is a copy: the Python string it came from may be gone by the time a message is written.
struct Crumb {
  const Crumb* parent;
  std::string key;  // object member, or empty for an array element
  std::size_t index;
  bool member;
};

std::string spell(const Crumb* c) {
  std::vector<const Crumb*> chain;  // iterative: the depth is bounded, but a message never recurses
  for (; c; c = c->parent) chain.push_back(c);
  std::string out;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    out = (*it)->member ? io::join_path(out, (*it)->key) : io::join_path(out, (*it)->index);
  return out;
}

[[noreturn]] void refuse(const Crumb* at, const std::string& why) {
  const std::string path = spell(at);
  throw io::InputError(path.empty() ? "(top level)" : path, why);
}

// The C type name: no Python code runs to find it (a metaclass __name__ property could).
std::string type_name(PyObject* o) { return io::printable(Py_TYPE(o)->tp_name, 80); }

// A short repr for a message ("3", "b'k'"), or the type when repr itself fails (a 10**5000 int).
std::string shown(const py::object& o) {
  try {
    return io::printable(py::repr(o), 80);
  } catch (py::error_already_set&) {
    return "a " + type_name(o.ptr());
  }
}

// Python → JSON in one pass that takes a strong reference to every object before any Python code
// can run (tolist(), item(), a __getattr__), and copies every key and string into C++ at once:
// a value whose tolist() empties the dict being read cannot free what is being read. The CLI's
// input limits apply (io/limits.hpp: depth, number of values, bytes of text).
class Reader {
 public:
  json read(py::handle h, const Crumb* at, int depth, bool methods = true) {
    PyObject* o = h.ptr();
    if (++values_ > io::limits::kMaxValues)
      refuse(at, "more than " + std::to_string(io::limits::kMaxValues) +
                     " values in the document (limit of the input size, docs/cli.md \"Limits\")");
    if (o == Py_None) return json(nullptr);
    if (PyBool_Check(o)) return json(o == Py_True);
    if (PyLong_Check(o)) return integer(o, at);
    if (PyFloat_Check(o)) return real(o, at);
    if (PyUnicode_Check(o)) return json(text(o, at, "a string"));
    const bool container = PyDict_Check(o) || PyList_Check(o) || PyTuple_Check(o);
    if (container && depth >= io::limits::kMaxDepth)
      refuse(at, "nesting deeper than " + std::to_string(io::limits::kMaxDepth) + " levels (docs/cli.md \"Limits\")");
    if (PyDict_Check(o)) return mapping(o, at, depth);
    if (container) return sequence(o, at, depth);
    return other(h, at, depth, methods);
  }

 private:
  std::string text(PyObject* s, const Crumb* at, const char* what) {
    Py_ssize_t size = 0;
    const char* utf8 = PyUnicode_AsUTF8AndSize(s, &size);
    if (!utf8) {  // a lone surrogate ("\ud800") has no UTF-8 form
      PyErr_Clear();
      refuse(at, std::string(what) + " is not valid Unicode text (a lone surrogate?); JSON holds UTF-8 only");
    }
    bytes_ += std::size_t(size);
    if (bytes_ > io::limits::kMaxInputBytes)
      refuse(at, "more than " + std::to_string(io::limits::kMaxInputBytes) +
                     " bytes of text in the document (limit of the input size, docs/cli.md \"Limits\")");
    return std::string(utf8, std::size_t(size));
  }

  json integer(PyObject* o, const Crumb* at) {
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(o, &overflow);
    if (overflow == 0 && !(v == -1 && PyErr_Occurred())) return json(v);
    PyErr_Clear();
    if (overflow > 0) {
      const unsigned long long u = PyLong_AsUnsignedLongLong(o);
      if (!PyErr_Occurred()) return json(u);
      PyErr_Clear();
    }
    const double x = PyLong_AsDouble(o);  // as a JSON reader reads 1e30 written as an integer
    if (x == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      refuse(at, std::string("must be finite, got an integer ") + (overflow < 0 ? "below -1.8e308" : "above 1.8e308") +
                     " (beyond the range of a double, as 1e400 in a file)");
    }
    return json(x);
  }

  json real(PyObject* o, const Crumb* at) {
    const double x = PyFloat_AS_DOUBLE(o);
    if (!std::isfinite(x)) refuse(at, std::string("must be finite, got ") + (x != x ? "nan" : x > 0 ? "inf" : "-inf"));
    return json(x);
  }

  json mapping(PyObject* o, const Crumb* at, int depth) {
    // First the snapshot (strong references, no Python code between PyDict_Next calls) ...
    std::vector<std::pair<py::object, py::object>> items;
    items.reserve(std::size_t(PyDict_Size(o)));
    PyObject *key = nullptr, *value = nullptr;
    for (Py_ssize_t pos = 0; PyDict_Next(o, &pos, &key, &value);)
      items.emplace_back(py::reinterpret_borrow<py::object>(key), py::reinterpret_borrow<py::object>(value));
    // ... then the keys, copied, and only then the values (which may run Python code).
    std::vector<std::string> keys;
    keys.reserve(items.size());
    for (const auto& [k, v] : items) {
      if (!PyUnicode_Check(k.ptr())) refuse(at, "keys must be strings, got " + shown(k));
      keys.push_back(text(k.ptr(), at, "a key"));
    }
    json out = json::object();
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Crumb here{at, keys[i], 0, true};
      out[keys[i]] = read(items[i].second, &here, depth + 1);
    }
    return out;
  }

  json sequence(PyObject* o, const Crumb* at, int depth) {
    // A tuple of the elements (a new one for a list): later changes to the list do not reach it.
    const py::tuple items = py::reinterpret_steal<py::tuple>(PySequence_Tuple(o));
    if (!items) throw py::error_already_set();
    json out = json::array();
    const std::size_t n = items.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Crumb here{at, {}, i, false};
      out.push_back(read(items[i], &here, depth + 1));
    }
    return out;
  }

  // NumPy arrays and scalars (and anything else offering tolist() / item()): their Python value,
  // which must be plain (a numpy.longdouble's item() is a longdouble again: refused, not looped).
  json other(py::handle h, const Crumb* at, int depth, bool methods) {
    const std::string type = type_name(h.ptr());
    if (methods && !PyType_Check(h.ptr()))
      for (const char* method : {"tolist", "item"}) {
        py::object plain;
        try {
          if (!py::hasattr(h, method)) continue;
          plain = h.attr(method)();
        } catch (py::error_already_set& e) {
          if (!e.matches(PyExc_Exception)) throw;  // KeyboardInterrupt stays what it is
          refuse(at, "a " + type + " whose " + method + "() raised: " + io::printable(e.what(), 200));
        }
        --values_;  // the object and its value are one value
        return read(plain, at, depth, false);
      }
    if (!methods)
      refuse(at, "a " + type + " (what tolist()/item() of a NumPy value returned) cannot be written as JSON exactly; "
                 "convert it with float() or int()");
    refuse(at, "a " + type + " cannot be written as JSON (use dict, list, str, int, float, bool or None)");
  }

  std::size_t values_ = 0, bytes_ = 0;
};

}  // namespace

json to_json(py::handle value, const std::string& path) {
  Reader reader;
  if (path.empty()) return reader.read(value, nullptr, 0);
  const Crumb root{nullptr, path, 0, true};
  return reader.read(value, &root, 0);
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
      return checked(PyUnicode_DecodeUTF8(s.data(), Py_ssize_t(s.size()), "surrogateescape"));
    }
    case json::value_t::array: {
      py::object out = py::reinterpret_steal<py::object>(checked(PyList_New(Py_ssize_t(v.size()))));
      for (std::size_t i = 0; i < v.size(); ++i) PyList_SET_ITEM(out.ptr(), Py_ssize_t(i), build(v[i]));
      return out.release().ptr();
    }
    case json::value_t::object: {
      py::object out = py::reinterpret_steal<py::object>(checked(PyDict_New()));
      for (auto it = v.begin(); it != v.end(); ++it) {
        // The whole key (a NUL inside it must not cut it short and merge two keys).
        const std::string& k = it.key();
        const py::object key = py::reinterpret_steal<py::object>(
            checked(PyUnicode_DecodeUTF8(k.data(), Py_ssize_t(k.size()), "surrogateescape")));
        const py::object value = py::reinterpret_steal<py::object>(build(it.value()));
        if (PyDict_SetItem(out.ptr(), key.ptr(), value.ptr()) != 0) throw py::error_already_set();
      }
      return out.release().ptr();
    }
    default: Py_RETURN_NONE;  // binary / discarded: never produced by io/
  }
}
}  // namespace

py::object to_python(const json& v) { return py::reinterpret_steal<py::object>(build(v)); }

}  // namespace luding::python
