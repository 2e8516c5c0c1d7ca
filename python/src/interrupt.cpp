#include "interrupt.hpp"

#include <stdexcept>

namespace luding::python {

namespace {
constexpr auto kPollEvery = std::chrono::milliseconds(20);  // Ctrl-C answered within ~1/50 s
}

void Interrupt::poll() {
  if (std::this_thread::get_id() != owner_ || error_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kPollEvery) return;
  last_ = now;
  pybind11::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    error_.emplace();  // fetches the handler's exception (KeyboardInterrupt) while we hold the GIL
    throw Interrupted{};
  }
}

void Interrupt::raise() {
  if (error_) throw *error_;
  throw std::logic_error("interrupted without a Python error");  // not reached: poll sets error_ first
}

}  // namespace luding::python
