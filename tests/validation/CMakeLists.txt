hvisim_add_gtest(validation_tests
  SOURCES reference_data_test.cpp verdict_test.cpp whipple_scenario_test.cpp report_writer_test.cpp
          single_wall_test.cpp run_results_test.cpp
  LIBS hvisim_validation hvisim_scenario)

# hvisim validate --quick end to end (about 2-3 minutes on 2 cores): every case present in
# report.md, report.html and report.json, none errored; a second command reuses the runs. One
# ctest entry, labelled unit and validation, so that CI runs it.
add_executable(validation_cli_tests validate_cli_test.cpp)
target_link_libraries(validation_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main hvisim_warnings)
target_compile_definitions(validation_cli_tests PRIVATE HVISIM_BINARY="$<TARGET_FILE:hvisim>")
add_dependencies(validation_cli_tests hvisim)
add_test(NAME validation.quick_report COMMAND validation_cli_tests)
set_tests_properties(validation.quick_report PROPERTIES LABELS "unit;validation" TIMEOUT 900
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
