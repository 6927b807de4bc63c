# libFuzzer target for the scenario parser (HVISIM_BUILD_FUZZERS=ON, clang only; see docs/robustness.md).
# ctest -L fuzz runs it for HVISIM_FUZZ_SECONDS on a seed corpus of examples/ and tests/bad_inputs/.
add_executable(scenario_fuzzer scenario_fuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE hvisim_scenario hvisim_warnings)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)

set(HVISIM_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz ctest entry runs the fuzzer (seconds)")
set(_work "${CMAKE_CURRENT_BINARY_DIR}/scenario_corpus")
set(_artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
file(MAKE_DIRECTORY "${_work}" "${_artifacts}")
# New inputs go to the first folder (in the build tree); the seed folders are only read.
add_test(NAME fuzz.scenario_parser
         COMMAND scenario_fuzzer -max_total_time=${HVISIM_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                 -max_len=8192 -print_final_stats=1
                 -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict -artifact_prefix=${_artifacts}/
                 ${_work} ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tests/bad_inputs)
math(EXPR _fuzz_timeout "${HVISIM_FUZZ_SECONDS} + 120")
set_tests_properties(fuzz.scenario_parser PROPERTIES LABELS fuzz TIMEOUT ${_fuzz_timeout})
