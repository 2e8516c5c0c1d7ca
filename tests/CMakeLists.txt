# Tests mirror src/: one executable per module, Catch2 v2 (Debian 12).
find_package(Catch2 2 REQUIRED)
include(Catch)
add_library(luding_test_main STATIC test_main.cpp)
target_link_libraries(luding_test_main PUBLIC Catch2::Catch2)
target_include_directories(luding_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})  # section5.hpp

foreach(module model dem analytic integrate engine fit io app cli)
  add_subdirectory(${module})
endforeach()
add_subdirectory(fuzz)  # fuzz_replay of tests/fuzz/regressions (always); libFuzzer targets with LUDINGCAL_FUZZ=ON + Clang
add_subdirectory(stress)  # numerical stress suite: test_stress (exact vs GSL grid, thresholds, long quasi-static cycles)
