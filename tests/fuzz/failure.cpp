#include <cstdio>
#include <cstdlib>

#include "checks.hpp"

namespace luding::fuzz {

void fail(const char* target, const std::string& what) {
  std::fprintf(stderr, "fuzz check failed [%s]: %s\n", target, what.c_str());
  std::fflush(stderr);
  std::abort();
}

bool check_input(const std::string& target, const std::uint8_t* data, std::size_t size) {
  if (target == "case")
    check_case_input(data, size);
  else if (target == "law")
    check_law_input(data, size);
  else if (target == "target")
    check_target_input(data, size);
  else
    return false;
  return true;
}

}  // namespace luding::fuzz
