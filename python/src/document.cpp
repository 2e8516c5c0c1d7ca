#include "document.hpp"

#include "convert.hpp"
#include "io/case.hpp"

namespace py = pybind11;

namespace luding::python {

Document document(py::handle h) {
  if (PyUnicode_Check(h.ptr()) || py::hasattr(h, "__fspath__")) {
    Document d{nullptr, py::str(py::module_::import("os").attr("fspath")(h))};
    d.json = d.guard([&] { return io::read_json_file(d.file); });
    return d;
  }
  return {to_json(h), ""};  // a non-object is refused by io/ with the CLI's message
}

void register_errors(py::module_& m) {
  static py::exception<io::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error.attr("__module__") = "ludingcal";
  input_error.attr("__doc__") =
      "Invalid input: the message is the CLI's (JSON path and value); .path is the JSON path.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::InputError& e) {
      const auto type = py::reinterpret_borrow<py::object>(input_error);
      py::object err = type(e.what());
      err.attr("path") = e.path();
      PyErr_SetObject(type.ptr(), err.ptr());
    }
  });
}

}  // namespace luding::python
