# app/: the command table and the commands' runs (results, the reference check, verify's runner).
file(GLOB APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_app ${APP_TESTS})
target_link_libraries(test_app PRIVATE luding_app luding_test_main luding_warnings)
catch_discover_tests(test_app TEST_PREFIX "app/")
target_compile_definitions(test_app PRIVATE LUDINGCAL_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
