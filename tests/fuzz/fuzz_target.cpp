// libFuzzer entry point: TARGET.json parsing (checks_target.cpp).
#include "checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  luding::fuzz::check_target_input(data, size);
  return 0;
}
