hvisim_add_gtest(app_tests SOURCES cli_test.cpp restart_test.cpp ballistic_limit_cli_test.cpp progress_test.cpp
                 LIBS hvisim_app hvisim_scenario hvisim_checkpoint nlohmann_json::nlohmann_json)
add_dependencies(app_tests hvisim)

# The engine's acceptance scene, end to end through the executable (about 2 minutes on 2 cores).
if(HVISIM_PYTHON)
  add_test(NAME app.acceptance_small_perforation
           COMMAND "${HVISIM_PYTHON}" ${CMAKE_CURRENT_SOURCE_DIR}/check_acceptance.py
                   --hvisim $<TARGET_FILE:hvisim>
                   --scenario ${PROJECT_SOURCE_DIR}/examples/small_perforation.toml)
  set_tests_properties(app.acceptance_small_perforation PROPERTIES LABELS "unit;acceptance"
                       SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# Every file of tests/bad_inputs/ through `hvisim run`: exit code 2, the expected message, no run.
hvisim_add_gtest(app_bad_input_tests SOURCES bad_inputs_cli_test.cpp)
add_dependencies(app_bad_input_tests hvisim)
