# tests/dem: dialect force routines, replays, MercuryDPM's own numbers, real LIGGGHTS / Yade runs.
file(GLOB DEM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_dem ${DEM_TESTS})
target_link_libraries(test_dem PRIVATE luding_dem luding_engine luding_test_main luding_warnings)
catch_discover_tests(test_dem TEST_PREFIX "dem/")
target_link_libraries(test_dem PRIVATE luding_app)
# The docs/dialects.md table generator (not a test).
add_executable(dem_table dem_table.cpp)
target_link_libraries(dem_table PRIVATE luding_dem luding_engine luding_warnings)
add_executable(dem_bench dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE luding_dem luding_engine luding_warnings)
add_executable(oblique_bench oblique_bench.cpp)
target_link_libraries(oblique_bench PRIVATE luding_dem luding_engine luding_warnings)
add_test(NAME dem/export_golden COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:ludingcal> ${PROJECT_SOURCE_DIR})
