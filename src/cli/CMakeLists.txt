# cli/: one file per subcommand (CLI11 only here); main.cpp stays tiny.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(luding_cli STATIC ${CLI_SOURCES})
target_include_directories(luding_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_cli PUBLIC luding_app CLI11::CLI11 PRIVATE luding_warnings)
add_executable(ludingcal main.cpp)
target_link_libraries(ludingcal PRIVATE luding_cli luding_warnings)
set_target_properties(ludingcal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The C++ runtime linked in: every command starts ~1 ms sooner (7.2 → 6.2 ms for --version, fewer
# symbols for the loader to bind; docs/benchmarks.md). Not under the sanitizers, whose runtime
# expects the shared one.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT LUDINGCAL_SANITIZE)
  target_link_options(ludingcal PRIVATE -static-libstdc++ -static-libgcc)
endif()
