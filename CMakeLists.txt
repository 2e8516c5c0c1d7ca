cmake_minimum_required(VERSION 3.22)
project(ludingcal VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(cmake/Warnings.cmake)
include(cmake/Dependencies.cmake)
include(cmake/Sanitizers.cmake)

add_subdirectory(src)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(python)  # `import ludingcal` (pybind11; LUDINGCAL_PYTHON=AUTO|ON|OFF, docs/python.md)

option(LUDINGCAL_BENCHMARKS "Build the benchmarks in tools/" ON)
if(LUDINGCAL_BENCHMARKS)
  add_subdirectory(tools)
endif()
