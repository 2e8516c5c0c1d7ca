# app/: the commands (command.hpp): one table of {name, input, options with ranges, run}, looped
# over by cli/ (CLI11) and the Python module. Runs the engines and the fit; io/ reads and writes.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(luding_app STATIC ${APP_SOURCES})
target_include_directories(luding_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_app PUBLIC luding_io PRIVATE luding_warnings)
