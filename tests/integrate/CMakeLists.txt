# Tests of the GSL event loop and the Verlet baseline, mirroring src/integrate/. The exact solver
# (analytic/) is linked here only, as the independent yardstick.
add_executable(test_integrate
  test_exact.cpp test_steppers.cpp test_energy.cpp test_capture.cpp test_verlet.cpp
  test_oblique.cpp test_oblique_frame.cpp test_errors.cpp test_rigid_body.cpp)
target_link_libraries(test_integrate PRIVATE luding_integrate luding_analytic luding_test_main
                      luding_warnings)
catch_discover_tests(test_integrate TEST_PREFIX "integrate/")
