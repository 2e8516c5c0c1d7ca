file(GLOB ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_engine ${ENGINE_TESTS})
target_link_libraries(test_engine PRIVATE luding_engine luding_test_main luding_warnings)
catch_discover_tests(test_engine TEST_PREFIX "engine/")
