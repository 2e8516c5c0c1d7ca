# Numerical stress suite (issue "Work-precision benchmark and numerical stress suite", item 4):
# exact solver against the default GSL method over a parameter grid, thresholds, chattering,
# long quasi-static cycles. The full grid is tagged [.long]: `test_stress "[.long]"`.
if(TARGET luding_engine AND TARGET luding_analytic AND TARGET luding_integrate)
  file(GLOB STRESS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  add_executable(test_stress ${STRESS_TESTS})
  target_link_libraries(test_stress PRIVATE luding_engine luding_test_main luding_warnings)
  catch_discover_tests(test_stress TEST_PREFIX "stress/")
endif()
# Open findings are tagged [.finding]: hidden from the default run until the engine is fixed;
# run them with `test_stress "[.finding]"` (docs/benchmarks.md). Open: the quasi-static walker's
# branch labels (engine/curve.cpp: loop-work grid, shallow load). The GSL findings (degenerate
# kp/k1 = 1 + 1e-9 lines, capture before the compression peak, undamped f0 chattering, reduced
# grid) are fixed and run by default.
