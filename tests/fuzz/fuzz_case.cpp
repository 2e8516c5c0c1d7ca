// libFuzzer entry point: CASE.json parsing (checks_case.cpp).
#include "checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  luding::fuzz::check_case_input(data, size);
  return 0;
}
