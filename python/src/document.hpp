#pragma once
// What the functions accept as a document (a dict, or the path of a JSON file, read as the CLI
// reads it) and how library errors become Python exceptions:
//   io::InputError        → ludingcal.InputError (a ValueError; .path = the JSON path)   [CLI exit 2]
//   std::invalid_argument → ValueError                                                  [CLI exit 2]
//   any other exception   → RuntimeError                                                [CLI exit 1]
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "io/error.hpp"

namespace luding::python {

struct Document {
  nlohmann::json json;
  std::string file;  // "" for a dict
  // Runs f; input errors of a file name the file, as io::load_case does: "... (in FILE)".
  template <class F>
  auto guard(F&& f) const {
    try {
      return f();
    } catch (const io::InputError& e) {
      if (file.empty()) throw;
      throw io::InputError(e.path(), e.message() + " (in " + file + ")");
    }
  }
};

// dict (any value JSON holds) → its JSON; str / os.PathLike → the file's JSON.
Document document(pybind11::handle h);

void register_errors(pybind11::module_& m);

}  // namespace luding::python
