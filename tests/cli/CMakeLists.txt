# Command-line behaviour: the outside contract of docs/cli.md.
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
set_tests_properties(cli/curve_csv PROPERTIES PASS_REGULAR_EXPRESSION "overlap \\[m\\],force \\[N\\],f_hys \\[N\\],branch,kind")
add_test(NAME cli/params COMMAND ${LUDINGCAL} params)
set_tests_properties(cli/params PROPERTIES PASS_REGULAR_EXPRESSION "coefficientMaxElasticStiffness")
add_test(NAME cli/curve_plot COMMAND sh -c "${LUDINGCAL} curve ${PROJECT_SOURCE_DIR}/cases/curve-section5.json --plot curve_plot_test.svg -o curve_plot_test.json && grep -q '<svg' curve_plot_test.svg")
# issue 12: extreme but valid inputs are computed with finite numbers (no null in the result);
# the refused extremes are in tests/io/malformed (expected.tsv, third column the command).
add_test(NAME cli/sweep_list_1e6 COMMAND sh -c "${LUDINGCAL} sweep ${CMAKE_CURRENT_SOURCE_DIR}/extremes/sweep-list-fast.json -q | grep -Ec '\"(impact|rebound|plastic|viscous|friction|left|restitution|max_overlap)\": null' | grep -qx 0")
add_test(NAME cli/velocity_1e-142 COMMAND sh -c "${LUDINGCAL} collide ${CMAKE_CURRENT_SOURCE_DIR}/extremes/velocity-1e-142.json | grep -q '\"restitution\": 1.0'")
add_test(NAME cli/synth_description_not_string COMMAND sh -c "sed -E 's/\"description\": \"[^\"]*\"/\"description\": [1]/' ${PROJECT_SOURCE_DIR}/cases/fit-noisy.synth.json > synth_desc.json; ${LUDINGCAL} synth synth_desc.json 2>&1 | grep -q 'description: must be a string'; s=$?; ${LUDINGCAL} synth synth_desc.json >/dev/null 2>&1; test $? -eq 2 -a $s -eq 0")
add_test(NAME cli/check_reference_without_command COMMAND sh -c "rm -rf ref_nocmd && mkdir ref_nocmd && printf '{\"case_file\": \"x.json\"}' > ref_nocmd/a.json; ${LUDINGCAL} check ref_nocmd 2>&1 | grep -q 'a.json.command: missing'; s=$?; ${LUDINGCAL} check ref_nocmd >/dev/null 2>&1; test $? -eq 2 -a $s -eq 0")
# Output failures and limits (docs/cli.md "Limits and failures").
add_test(NAME cli/output_failures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_failures.sh ${LUDINGCAL} ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli/output_devices COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_devices.sh ${LUDINGCAL} ${PROJECT_SOURCE_DIR}/cases/curve-section5.json)
set_tests_properties(cli/output_devices PROPERTIES SKIP_RETURN_CODE 77)
# docs/parameters.md is generated from the parameter table; regenerate with
# `build/ludingcal params > docs/parameters.md`.
add_test(NAME cli/parameters_doc_matches_table COMMAND sh -c "${LUDINGCAL} params | diff - ${PROJECT_SOURCE_DIR}/docs/parameters.md")
# Frictions of issue 11 item 9: each must exit 2 with a message that says what to do.
set(CASES ${PROJECT_SOURCE_DIR}/cases)
add_test(NAME cli/typo_command_names_the_commands COMMAND sh -c
         "${LUDINGCAL} colide ${CASES}/collide-adhesive.json 2>&1 >/dev/null | grep -q 'unknown command \"colide\" (did you mean \"collide\"?); the commands are curve, collide'; s=$?; ${LUDINGCAL} colide x 2>/dev/null; test $? -eq 2 && test $s -eq 0")
add_test(NAME cli/target_file_to_collide_says_so COMMAND sh -c
         "${LUDINGCAL} collide ${CASES}/fit-noisy.json 2>&1 | grep -q 'this is a fit file'; s=$?; ${LUDINGCAL} collide ${CASES}/fit-noisy.json 2>/dev/null; test $? -eq 2 && test $s -eq 0")
# An unsupported plot format is refused before anything is computed: exit 2, no result file.
add_test(NAME cli/plot_format_checked_first COMMAND sh -c
         "rm -f plot_first.json; ${LUDINGCAL} sweep ${CASES}/sweep-sticking.json --plot x.pdf -o plot_first.json 2>&1 | grep -q 'must end in .svg or .png'; s=$?; ${LUDINGCAL} sweep ${CASES}/sweep-sticking.json -q --plot x.pdf -o plot_first.json 2>/dev/null; test $? -eq 2 && test $s -eq 0 && test ! -e plot_first.json")
# A stuck point (stuck = 1) has an empty contact_time cell, not "nan"; the header carries units.
add_test(NAME cli/sweep_csv_stuck_contact_time_empty COMMAND sh -c
         "${LUDINGCAL} sweep ${CASES}/sweep-sticking.json -q --csv > sweep_stuck.csv && grep -q '^velocity \\[m/s\\],restitution,stuck,contact_time \\[s\\]' sweep_stuck.csv && grep -Eq '^[^,]+,0,1,,' sweep_stuck.csv && ! grep -q nan sweep_stuck.csv")
# A verlet result reports the step it took (dt = pi sqrt(m*/kp)/50 by default).
add_test(NAME cli/verlet_reports_dt COMMAND sh -c
         "${LUDINGCAL} collide ${CASES}/collide-adhesive.json --method verlet | grep -q '\"dt\": [0-9]'")
# synth has no plot option any more (it writes a TARGET.json).
add_test(NAME cli/synth_has_no_plot COMMAND sh -c "${LUDINGCAL} synth --help | grep -q -- --plot; test $? -ne 0")
# Oblique results carry their tangential part in CSV (issue 11 item 9): collide appends the
# tangential displacement, velocity and force of every sample, sweep the tangential restitution
# and the spins; every row has as many cells as the header. Head-on headers are unchanged.
add_test(NAME cli/oblique_collide_csv_has_tangential_columns COMMAND sh -c
         "${LUDINGCAL} collide ${CASES}/collide-oblique.json -q --csv > oblique.csv && head -1 oblique.csv | grep -qx 't \\[s\\],overlap \\[m\\],rate \\[m/s\\],force \\[N\\],branch,tangential_displacement \\[m\\],tangential_velocity \\[m/s\\],tangential_force \\[N\\]' && awk -F, 'NF != 8 { exit 1 }' oblique.csv")
add_test(NAME cli/head_on_collide_csv_has_no_tangential_columns COMMAND sh -c
         "${LUDINGCAL} collide ${CASES}/collide-adhesive.json -q --csv | head -1 | grep -qx 't \\[s\\],overlap \\[m\\],rate \\[m/s\\],force \\[N\\],branch'")
add_test(NAME cli/oblique_sweep_csv_has_tangential_columns COMMAND sh -c
         "${LUDINGCAL} sweep ${CMAKE_CURRENT_SOURCE_DIR}/oblique/sweep-oblique.json -q --csv > oblique_sweep.csv && head -1 oblique_sweep.csv | grep -q ',exit_velocity \\[m/s\\],restitution_tangential,spin_out_i \\[rad/s\\],spin_out_j \\[rad/s\\]$' && awk -F, 'NF != 11 { exit 1 }' oblique_sweep.csv && test $(wc -l < oblique_sweep.csv) -eq 8")
# issue 22 items 1, 5: a rigid_body collide writes the separation frame; an angle sweep's CSV
# starts with the angle and ends with the rebound angle (17 angles + the header, 14 columns).
add_test(NAME cli/rigid_body_collide_writes_separation COMMAND sh -c
         "${LUDINGCAL} collide ${CASES}/collide-oblique-rigid.json -q > rigid.json && grep -q '\"normal_turn_deg\": 5\\.' rigid.json && grep -q '\"rebound_angle_deg\": 88\\.' rigid.json")
add_test(NAME cli/sweep_angles_csv_has_angle_columns COMMAND sh -c
         "${LUDINGCAL} sweep ${CASES}/sweep-angles.json -q --csv > angles.csv && head -1 angles.csv | grep -q '^angle_deg \\[deg\\],velocity \\[m/s\\],.*,spin_out_j \\[rad/s\\],rebound_angle_deg \\[deg\\]$' && awk -F, 'NF != 13 { exit 1 }' angles.csv && test $(wc -l < angles.csv) -eq 18")
# A rigid_body angle sweep with one captured angle completes (docs/oblique.md "Capture"): 40° is
# stuck (stuck column 1, e = 0), 60° and 80° separate; before the capture rule the sweep failed.
add_test(NAME cli/rigid_body_angle_sweep_with_a_capture COMMAND sh -c
         "${LUDINGCAL} sweep ${CMAKE_CURRENT_SOURCE_DIR}/oblique/sweep-angles-capture.json -q --csv > capture_angles.csv && awk -F, 'NR > 1 { n += $4; if ($4 == 1) a = $1 } END { exit !(NR == 4 && n == 1 && a == 40) }' capture_angles.csv")
# issue 20 item 4: the export of a continuum fit without --dt is written at t_c/50 and says so
# (the shift in e at that step is replayed and stated); with --dt, at that step, the shift stated.
add_test(NAME cli/export_continuum_fit_states_its_step COMMAND sh -c
         "${LUDINGCAL} fit ${CASES}/fit-noisy.json -q -o dt_fit.json && ${LUDINGCAL} export dt_fit.json --to yade 2>dt_err0.txt | grep -q '^# units: SI (m, kg, s, N). dt = .* s = t_c/50 with'; s=$?; grep -q '^export: shift in e at dt = ' dt_err0.txt; r=$?; ${LUDINGCAL} export dt_fit.json --to yade --dt 1e-6 2>dt_err.txt | grep -q '^#   v = 0.02 m/s: e '; t=$?; grep -q '^export: shift in e at dt = 1e-06 s' dt_err.txt; test $s -eq 0 -a $r -eq 0 -a $t -eq 0 -a $? -eq 0")
# Issue 21 output classes: -o and --plot one file, descriptors written through, stdout of every
# command, 248-255-byte names, a FIFO in a check directory, check's replay options.
add_test(NAME cli/outputs_issue21 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs_issue21.sh ${LUDINGCAL} ${PROJECT_SOURCE_DIR})
# sweep.angles with dem: each point is the replay collide gives at that angle (JSON and CSV).
add_test(NAME cli/dem_angle_sweep_is_collide_per_angle COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/oblique/dem_angle_sweep.sh
         ${LUDINGCAL} ${CMAKE_CURRENT_SOURCE_DIR}/oblique/sweep-angles-yade.json)
# docs/walkthrough-new-powder.md: its commands on cases/walkthrough-*.json, its pasted output checked.
add_test(NAME cli/walkthrough_new_powder COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough_new_powder.sh ${LUDINGCAL} ${PROJECT_SOURCE_DIR})
# An export to a code without a constant pull-off force says on stderr that f0 is not in the text,
# and what to do (docs/dialects.md "Exports"); a code with f0 says nothing of it.
add_test(NAME cli/export_without_f0_says_so COMMAND sh -c
         "${LUDINGCAL} export ${PROJECT_SOURCE_DIR}/cases/collide-f0.json --to yade 2>&1 >/dev/null | grep -q 'yade has no pull-off force f0: f0 = -' && \
          ! ${LUDINGCAL} export ${PROJECT_SOURCE_DIR}/cases/collide-f0.json --to liggghts-luding 2>&1 >/dev/null | grep -q 'no pull-off'")
