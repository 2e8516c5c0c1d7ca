#pragma once
// Python objects <-> nlohmann::json, so that the module takes and returns the CLI's documents.
// Input errors name the JSON path of the offending value, like io/ does for a file.
#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>
#include <string>

namespace luding::python {

// dict / list / tuple / str / int / float / bool / None (and NumPy scalars and arrays, through
// their Python values) → JSON. Throws io::InputError(path, ...) for a non-string key, a
// non-finite float (JSON has none) or a type JSON cannot hold.
nlohmann::json to_json(pybind11::handle value, const std::string& path = "");

// JSON → dict / list / str / int / float / bool / None. A NaN double (which the CLI prints as
// null) becomes None, so the dict equals the CLI's JSON parsed by json.loads.
pybind11::object to_python(const nlohmann::json& value);

}  // namespace luding::python
