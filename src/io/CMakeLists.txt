# io/: JSON ↔ model types (the only module using nlohmann_json); validation with named keys; the
# fit problem of a TARGET.json and every command's result.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(luding_io STATIC ${IO_SOURCES})
target_include_directories(luding_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(luding_io PUBLIC LUDINGCAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(luding_io PUBLIC luding_model luding_engine luding_fit luding_dem nlohmann_json::nlohmann_json
                      PRIVATE luding_warnings)
