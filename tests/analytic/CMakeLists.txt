# Tests of the exact solver, mirroring src/analytic/.
add_executable(test_analytic
  test_oscillator.cpp test_roots.cpp test_closed_forms.cpp
  test_collide.cpp test_capture.cpp test_accounting.cpp test_crossing.cpp)
target_link_libraries(test_analytic PRIVATE luding_analytic luding_test_main luding_warnings)
catch_discover_tests(test_analytic TEST_PREFIX "analytic/")
