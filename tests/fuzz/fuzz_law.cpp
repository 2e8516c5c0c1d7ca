// libFuzzer entry point: the force law along an overlap sequence (checks_law.cpp).
#include "checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  luding::fuzz::check_law_input(data, size);
  return 0;
}
