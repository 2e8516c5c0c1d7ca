// ludingcal._core: the CLI's commands as functions on Python dicts (docs/python.md). Thin: every
// call goes through adapter.hpp into the same library the ludingcal executable links.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "adapter.hpp"
#include "arrays.hpp"
#include "convert.hpp"
#include "document.hpp"
#include "interrupt.hpp"
#include "io/error.hpp"

#include <cmath>

namespace py = pybind11;
using namespace pybind11::literals;
using luding::python::Interrupt;
using luding::python::SolverKeywords;

namespace luding::python::bind {
namespace {

using Opt = std::optional<std::string>;
using OptD = std::optional<double>;

unsigned thread_count(const std::optional<long>& threads) {
  if (!threads) return 0;  // all cores, as the CLI's default
  if (*threads < 1)
    throw std::invalid_argument("threads: must be >= 1 (or None: all cores), got " + std::to_string(*threads));
  return unsigned(*threads);
}

// Result document as a dict, with its dense columns under "arrays".
py::dict with_arrays(const nlohmann::json& doc, py::dict arrays) {
  py::dict d = to_python(doc);
  d["arrays"] = std::move(arrays);
  return d;
}

py::dict curve(py::handle c, int points) {
  const Document d = document(c);
  engine::Curve out;
  const nlohmann::json doc = d.guard([&] { return python::curve(d.json, points, &out); });
  return with_arrays(doc, curve_arrays(out));
}

py::dict collide(py::handle c, Opt method, OptD rel_tol, OptD abs_tol, bool trajectory) {
  const Document d = document(c);
  model::CollisionResult out;
  const SolverKeywords k{method, rel_tol, abs_tol};
  const nlohmann::json doc = d.guard([&] { return python::collide(d.json, k, trajectory, &out); });
  if (!trajectory) return to_python(doc);
  return with_arrays(doc, collision_arrays(out));
}

py::dict sweep(py::handle c, std::optional<long> threads, bool events, Opt method, OptD rel_tol, OptD abs_tol) {
  const Document d = document(c);
  const SolverKeywords k{method, rel_tol, abs_tol};
  const unsigned n = thread_count(threads);
  Interrupt stop;
  const nlohmann::json doc =
      stop.run([&] { return d.guard([&] { return python::sweep(d.json, k, n, events, [&] { stop.poll(); }); }); });
  return with_arrays(doc, sweep_arrays(doc));
}

py::dict fit(py::handle target, Opt method, OptD rel_tol, OptD abs_tol, Opt algorithm,
             std::optional<long> max_evaluations, std::optional<unsigned> seed) {
  const Document d = document(target);
  const FitKeywords k{{method, rel_tol, abs_tol}, algorithm, max_evaluations, seed};
  Interrupt stop;
  return to_python(stop.run([&] { return d.guard([&] { return python::fit(d.json, k, [&] { stop.poll(); }); }); }));
}

py::dict synth(py::handle spec, std::optional<bool> noise, std::optional<unsigned long long> seed) {
  const Document d = document(spec);
  return to_python(d.guard([&] { return python::synth(d.json, noise, seed); }));
}

py::array_t<double> restitution(py::handle c, py::array_t<double, py::array::c_style | py::array::forcecast> v,
                                std::optional<long> threads, Opt method, OptD rel_tol, OptD abs_tol) {
  const Document d = document(c);
  if (v.ndim() != 1)
    throw std::invalid_argument("velocities: must be one-dimensional, got " + std::to_string(v.ndim()) + " dimensions");
  std::vector<double> in(v.data(), v.data() + v.size());
  for (std::size_t i = 0; i < in.size(); ++i)  // JSON cannot hold them, so io/ would show them as null
    if (!std::isfinite(in[i]))
      throw io::InputError("velocities[" + std::to_string(i) + "]", "must be finite, got " + std::to_string(in[i]));
  if (in.empty()) return py::array_t<double>(0);
  const SolverKeywords k{method, rel_tol, abs_tol};
  const unsigned n = thread_count(threads);
  Interrupt stop;  // released GIL; restitution has no progress hook, it returns in ~µs per velocity
  const std::vector<double> e =
      stop.run([&] { return d.guard([&] { return python::restitution(d.json, in, k, n); }); });
  return py::array_t<double>(py::ssize_t(e.size()), e.data());
}

std::string export_text(py::handle doc, const std::string& code) {
  const Document d = document(doc);
  if (!export_available()) throw NotAvailable("export: this build of ludingcal has no DEM-code export yet");
  return d.guard([&] { return python::export_text(d.json, code); });
}

}  // namespace
}  // namespace luding::python::bind

PYBIND11_MODULE(_core, m) {
  namespace lp = luding::python;
  m.doc() =
      "ludingcal: the Luding (2008) adhesive elasto-plastic contact law - exact curves, collisions, "
      "sweeps, calibration (docs/python.md)";
  m.attr("__version__") = lp::version();
  m.attr("_export_available") = lp::export_available();
  lp::register_errors(m);
  m.def("curve", &lp::bind::curve, "case"_a, "points"_a = 0,
        "Quasi-static force-overlap curve along case['path'] (ludingcal curve).");
  m.def("collide", &lp::bind::collide, "case"_a, py::kw_only(), "method"_a = py::none(), "rel_tol"_a = py::none(),
        "abs_tol"_a = py::none(), "trajectory"_a = false,
        "One two-body collision at case['impact'] (ludingcal collide).");
  m.def("sweep", &lp::bind::sweep, "case"_a, "threads"_a = py::none(), py::kw_only(), "events"_a = false,
        "method"_a = py::none(), "rel_tol"_a = py::none(), "abs_tol"_a = py::none(),
        "Collisions over case['sweep']['velocities'] with sticking windows (ludingcal sweep); releases the GIL.");
  m.def("fit", &lp::bind::fit, "target"_a, py::kw_only(), "method"_a = py::none(), "rel_tol"_a = py::none(),
        "abs_tol"_a = py::none(), "algorithm"_a = py::none(), "max_evaluations"_a = py::none(), "seed"_a = py::none(),
        "Calibrate the free parameters of a TARGET document (ludingcal fit); releases the GIL.");
  m.def("synth", &lp::bind::synth, "spec"_a, py::kw_only(), "noise"_a = py::none(), "seed"_a = py::none(),
        "Synthetic TARGET document from known parameters (ludingcal synth).");
  m.def("restitution", &lp::bind::restitution, "case"_a, "velocities"_a, py::kw_only(), "threads"_a = py::none(),
        "method"_a = py::none(), "rel_tol"_a = py::none(), "abs_tol"_a = py::none(),
        "Normal restitution at each velocity (NumPy float64 in and out), without JSON results.");
  m.def("export", &lp::bind::export_text, "result_or_case"_a, "code"_a,
        "Ready-to-paste DEM input text for a fit result or a case (ludingcal export).");
  m.def(
      "_echo", [](py::handle doc) { return lp::to_python(lp::to_json(doc)); },
      "The document through the JSON conversion and back (tests, benchmarks).");
  m.def(
      "params", [] { return lp::to_python(lp::params()); }, "The contact parameter table (ludingcal params).");
}
