# Fit core on closed-form forward models; the engine-backed targets once engine/ collides.
set(fit_tests test_parameters.cpp test_fit_closed_form.cpp test_identifiability.cpp test_optimizer.cpp
              test_study.cpp test_synth.cpp)
get_target_property(fit_defs luding_fit INTERFACE_COMPILE_DEFINITIONS)
if(fit_defs AND "LUDINGCAL_FIT_TARGETS=1" IN_LIST fit_defs)
  list(APPEND fit_tests test_targets.cpp)
endif()
add_executable(test_fit ${fit_tests})
target_link_libraries(test_fit PRIVATE luding_fit luding_model luding_test_main luding_warnings)
catch_discover_tests(test_fit TEST_PREFIX "fit/")

# The fit command end to end (TARGET.json → result, SPEC.json → TARGET.json) and the worked
# examples of cases/, once the command-line library exists.
if(TARGET luding_cli AND "LUDINGCAL_FIT_TARGETS=1" IN_LIST fit_defs)
  add_executable(test_fit_cli test_fit_cli.cpp)
  target_link_libraries(test_fit_cli PRIVATE luding_cli luding_fit luding_test_main luding_warnings)
  target_compile_definitions(test_fit_cli PRIVATE LUDINGCAL_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
  catch_discover_tests(test_fit_cli TEST_PREFIX "fit/cli/")
endif()
