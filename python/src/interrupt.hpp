#pragma once
// Long runs (sweep, fit, restitution) release the GIL; Ctrl-C still stops them. The engines call
// a poll hook now and then (sweep progress, each fit evaluation); on the thread that called into
// the module, at most every 20 ms, it takes the GIL back for a moment and runs the Python signal
// handlers (PyErr_CheckSignals runs them only on the main thread). When a handler raised, the
// Python error is kept and Interrupted is thrown through the engine, which stops and rethrows it
// (engine::parallel_for, fit's NLopt trampoline); the binding then restores the Python error.
#include <pybind11/pybind11.h>
#include <chrono>
#include <exception>
#include <optional>
#include <thread>

namespace luding::python {

struct Interrupted : std::exception {
  const char* what() const noexcept override { return "interrupted"; }
};

class Interrupt {
 public:
  // The poll hook; valid while this object lives.
  void poll();
  // Runs body with the GIL released; a signal handler's exception (KeyboardInterrupt) is re-raised.
  template <class F>
  auto run(F&& body) {
    std::optional<decltype(body())> out;
    try {
      pybind11::gil_scoped_release release;
      out.emplace(body());
    } catch (const Interrupted&) {
      raise();
    }
    return std::move(*out);
  }

 private:
  [[noreturn]] void raise();
  std::thread::id owner_ = std::this_thread::get_id();
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::optional<pybind11::error_already_set> error_;
};

}  // namespace luding::python
