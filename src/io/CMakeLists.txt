# io/: JSON ↔ model types (the only module using nlohmann_json); validation with named keys.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(luding_io STATIC ${IO_SOURCES})
target_include_directories(luding_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_io PUBLIC luding_model nlohmann_json::nlohmann_json PRIVATE luding_warnings)
if(TARGET luding_engine)
  target_link_libraries(luding_io PUBLIC luding_engine)
endif()
target_link_libraries(luding_io PUBLIC luding_dem)
