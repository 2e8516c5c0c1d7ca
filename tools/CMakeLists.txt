# tools/: developer tools built with LUDINGCAL_BENCHMARKS=ON (the default). The benchmarks need
# Google Benchmark (Debian libbenchmark-dev) and the collision engine; without them they are skipped.
find_package(benchmark QUIET)
if(benchmark_FOUND AND TARGET luding_engine AND TARGET luding_analytic AND TARGET luding_integrate)
  add_subdirectory(bench)
else()
  message(STATUS "tools/bench skipped (needs Google Benchmark and the collision engine)")
endif()
