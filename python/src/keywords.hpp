#pragma once
// The keywords of a command table row (app/command.hpp) read from a Python call: positional
// arguments after the document in the row's order, keywords by name, each converted by its kind
// and checked against the row's range, as the CLI checks the same option.
#include <pybind11/pybind11.h>

#include <string>

#include "app/command.hpp"

namespace luding::python {

// TypeError for a keyword the row does not have (or a positional argument too many);
// io::InputError naming the keyword for a value of the wrong kind or outside its range.
app::Values keywords(const app::Command& row, const pybind11::args& args, const pybind11::kwargs& kwargs);

// The row's Python signature and summary: "sweep(case, threads=None, *, events=False, ...)\n--\n\n..."
// (the first line is the signature help() and inspect.signature show for a builtin).
std::string docstring(const app::Command& row);

// One option's value from Python, or nothing for None (InputError naming the keyword).
std::optional<nlohmann::json> keyword_value(const app::Option& o, pybind11::handle h);

}  // namespace luding::python
