# tools/bench: the work-precision benchmark (own min-of-N timing loop) and the Google Benchmark
# micro-benchmarks (docs/benchmarks.md). Tools, not tests: only the `--quick` smoke run is a ctest.
add_library(luding_bench_common STATIC cases.cpp measure.cpp reference.cpp)
target_include_directories(luding_bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(luding_bench_common PUBLIC luding_engine PRIVATE luding_warnings)

add_executable(bench_work_precision work_precision.cpp grid.cpp summary.cpp report.cpp plot.cpp)
target_link_libraries(bench_work_precision PRIVATE luding_bench_common luding_warnings)

add_executable(bench_micro EXCLUDE_FROM_ALL micro.cpp)  # built by tools/work_precision.sh
target_link_libraries(bench_micro PRIVATE luding_bench_common benchmark::benchmark luding_warnings)
target_include_directories(bench_micro PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # section5.hpp: the §5 law

if(BUILD_TESTING)
  add_test(NAME bench/work_precision_quick
           COMMAND bench_work_precision --quick --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(bench/work_precision_quick PROPERTIES TIMEOUT 60 LABELS bench)
endif()

add_executable(bench_profile profile.cpp)  # per-case cost, sweep CPU, callgrind driver (instructions.sh)
target_link_libraries(bench_profile PRIVATE luding_bench_common luding_warnings)

add_executable(bench_oblique_replay oblique_replay.cpp)  # oblique replay throughput (docs/dialects.md)
target_link_libraries(bench_oblique_replay PRIVATE luding_engine luding_warnings)
