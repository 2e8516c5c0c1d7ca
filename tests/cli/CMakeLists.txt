# Command-line behaviour: the outside contract of interface.md.
set(LUDINGCAL $<TARGET_FILE:ludingcal>)
add_test(NAME cli/reference_check COMMAND ${LUDINGCAL} check ${PROJECT_SOURCE_DIR}/reference)
add_test(NAME cli/version COMMAND ${LUDINGCAL} --version)
set_tests_properties(cli/version PROPERTIES PASS_REGULAR_EXPRESSION "ludingcal ${PROJECT_VERSION}")
add_test(NAME cli/help COMMAND ${LUDINGCAL} --help)
set_tests_properties(cli/help PROPERTIES PASS_REGULAR_EXPRESSION "curve.*check")
add_test(NAME cli/curve_help COMMAND ${LUDINGCAL} curve --help)
set_tests_properties(cli/curve_help PROPERTIES PASS_REGULAR_EXPRESSION "--plot")
add_test(NAME cli/no_subcommand_exits_2 COMMAND sh -c "${LUDINGCAL}; test $? -eq 2")
add_test(NAME cli/unknown_option_exits_2 COMMAND sh -c "${LUDINGCAL} curve ${PROJECT_SOURCE_DIR}/cases/curve-section5.json --bogus; test $? -eq 2")
add_test(NAME cli/missing_file_exits_2 COMMAND sh -c "${LUDINGCAL} curve /nonexistent.json; test $? -eq 2")
add_test(NAME cli/malformed_corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh ${LUDINGCAL}
         ${PROJECT_SOURCE_DIR}/tests/io/malformed curve)
add_test(NAME cli/curve_csv COMMAND ${LUDINGCAL} curve ${PROJECT_SOURCE_DIR}/cases/curve-section5.json --csv)
set_tests_properties(cli/curve_csv PROPERTIES PASS_REGULAR_EXPRESSION "overlap,force,f_hys,branch,kind")
add_test(NAME cli/params COMMAND ${LUDINGCAL} params)
set_tests_properties(cli/params PROPERTIES PASS_REGULAR_EXPRESSION "coefficientMaxElasticStiffness")
add_test(NAME cli/curve_plot COMMAND sh -c "${LUDINGCAL} curve ${PROJECT_SOURCE_DIR}/cases/curve-section5.json --plot curve_plot_test.svg -o curve_plot_test.json && grep -q '<svg' curve_plot_test.svg")
# Output failures and limits (docs/cli.md "Limits and failures").
add_test(NAME cli/output_failures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_failures.sh ${LUDINGCAL} ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli/output_devices COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_devices.sh ${LUDINGCAL} ${PROJECT_SOURCE_DIR}/cases/curve-section5.json)
set_tests_properties(cli/output_devices PROPERTIES SKIP_RETURN_CODE 77)
# docs/parameters.md is generated from the parameter table; regenerate with
# `build/ludingcal params > docs/parameters.md`.
add_test(NAME cli/parameters_doc_matches_table COMMAND sh -c "${LUDINGCAL} params | diff - ${PROJECT_SOURCE_DIR}/docs/parameters.md")
