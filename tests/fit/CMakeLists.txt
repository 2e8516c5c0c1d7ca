add_executable(test_fit test_parameters.cpp test_fit_closed_form.cpp test_identifiability.cpp
                        test_optimizer.cpp test_study.cpp)
target_link_libraries(test_fit PRIVATE luding_fit luding_model luding_test_main luding_warnings)
catch_discover_tests(test_fit TEST_PREFIX "fit/")
