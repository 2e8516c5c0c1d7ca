# Fuzzing (tools/hardening.sh): the checks are one library, used by
#  - fuzz_replay (any compiler, always built): the seed corpus and every input kept in
#    regressions/<target>/ run as ordinary ctest cases, so the regular suite covers them;
#  - fuzz_<target> (libFuzzer, only with -DLUDINGCAL_FUZZ=ON and Clang). For coverage feedback
#    the project's libraries need -fsanitize=fuzzer-no-link too: hardening.sh configures the
#    fuzz build with CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined ...".
option(LUDINGCAL_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)

set(FUZZ_TARGETS case law target)
set(FUZZ_CHECK_SOURCES failure.cpp invariants.cpp case_mutator.cpp checks_case.cpp checks_law.cpp checks_target.cpp)

add_library(luding_fuzz_checks STATIC ${FUZZ_CHECK_SOURCES})
target_include_directories(luding_fuzz_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(luding_fuzz_checks PUBLIC luding_io luding_engine luding_model PRIVATE luding_warnings)

add_executable(fuzz_replay replay.cpp)
target_link_libraries(fuzz_replay PRIVATE luding_fuzz_checks luding_warnings)

foreach(target ${FUZZ_TARGETS})
  add_test(NAME fuzz/corpus/${target}
           COMMAND fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  file(GLOB regressions LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/*)
  foreach(input ${regressions})
    get_filename_component(name ${input} NAME)
    add_test(NAME fuzz/regression/${target}/${name} COMMAND fuzz_replay ${target} ${input})
  endforeach()
  # regressions/<target>/open/: findings not fixed yet. Registered but DISABLED (ctest lists them
  # as "Not Run (Disabled)"); the fix moves the file up to regressions/<target>/.
  file(GLOB open_regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}/open/*)
  foreach(input ${open_regressions})
    get_filename_component(name ${input} NAME)
    add_test(NAME fuzz/regression-open/${target}/${name} COMMAND fuzz_replay ${target} ${input})
    set_tests_properties(fuzz/regression-open/${target}/${name} PROPERTIES DISABLED TRUE)
  endforeach()
endforeach()

if(LUDINGCAL_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  foreach(target ${FUZZ_TARGETS})
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE luding_fuzz_checks luding_warnings)
  endforeach()
endif()
