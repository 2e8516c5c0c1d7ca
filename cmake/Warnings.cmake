# One concern: compiler warnings for every project target (clean under -Wall -Wextra -Wpedantic).
add_library(luding_warnings INTERFACE)
target_compile_options(luding_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports a false -Wrestrict inside libstdc++ for "literal" + std::string at -O2
# (GCC bug 105329); it points into char_traits.h, not at project code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(luding_warnings INTERFACE -Wno-restrict)
endif()
