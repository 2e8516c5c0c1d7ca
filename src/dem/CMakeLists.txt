# dem/: DEM-code dialects (force routines as each code's source reads) and their fixed-step
# replays (docs/dialects.md). Depends on model/ only.
file(GLOB DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(luding_dem STATIC ${DEM_SOURCES})
target_include_directories(luding_dem PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(luding_dem PUBLIC luding_model PRIVATE luding_warnings)
