file(GLOB IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_io ${IO_TESTS})
target_link_libraries(test_io PRIVATE luding_app luding_test_main luding_warnings)
target_compile_definitions(test_io PRIVATE LUDINGCAL_MALFORMED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/malformed"
                                   LUDINGCAL_VERIFY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/verify")
catch_discover_tests(test_io TEST_PREFIX "io/")
# `ludingcal verify` in the real LIGGGHTS and Yade on the bundled fits (tests/io/verify, ~40 s);
# skipped (77) without the binaries.
add_test(NAME io/verify_real_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/verify/verify.sh $<TARGET_FILE:ludingcal>
         ${CMAKE_CURRENT_SOURCE_DIR}/verify)
set_tests_properties(io/verify_real_codes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# `shared` naming a symbol that is not a fittable parameter: exit 2 naming shared[k] and the value,
# no output file (docs/fit.md "Several materials").
add_test(NAME io/pairs_shared_bad_symbol COMMAND sh -c
         "python3 -c \"import json,sys; t=json.load(open(sys.argv[1])); t['shared']=['phi_f','stiffness']; json.dump(t,open('pairs_bad_shared.json','w'))\" ${CMAKE_CURRENT_SOURCE_DIR}/verify/fit-pairs.target.json && \
          $<TARGET_FILE:ludingcal> fit pairs_bad_shared.json -q -o pairs_bad_shared_out.json 2> pairs_bad_shared.err; \
          test $? -eq 2 && grep -q 'shared\\[1\\].*\"stiffness\"' pairs_bad_shared.err && test ! -e pairs_bad_shared_out.json")
# `shared` with dt-aware (LIGGGHTS replay) pairs: the bundled bead-bead and bead-wall data fitted
# with one k1 (their synthetic truths are 1e4 N/m both); one block per pair, the same k1 in both.
add_test(NAME io/pairs_shared_dem COMMAND sh -c
         "python3 -c \"import json,sys; t=json.load(open(sys.argv[1])); t['shared']=['k1']; json.dump(t,open('pairs_shared_dem.json','w'))\" ${CMAKE_CURRENT_SOURCE_DIR}/verify/fit-pairs.target.json && \
          $<TARGET_FILE:ludingcal> fit pairs_shared_dem.json -q -o pairs_shared_dem_out.json && \
          python3 -c \"import json; r=json.load(open('pairs_shared_dem_out.json')); b=r['pairs']; k=r['shared'][0]['value']; \
assert [p['parameters']['k1'] for p in b] == [k, k] and all(p['converged'] and p['method'] == 'dem:liggghts-luding' for p in b), b; \
assert abs(k / 1e4 - 1) < 0.01 and abs(b[0]['joint_objective'] - b[0]['objective'] - b[1]['objective']) <= 1e-12 * b[0]['joint_objective'], k\"")
