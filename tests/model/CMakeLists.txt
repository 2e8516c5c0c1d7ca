add_executable(test_model test_law.cpp test_switching.cpp test_stiffness.cpp test_rules.cpp test_damping_step.cpp test_ledger.cpp test_oblique.cpp)
target_link_libraries(test_model PRIVATE luding_model luding_test_main luding_warnings)
catch_discover_tests(test_model TEST_PREFIX "model/")
