# analysis tests: GoogleTest suite on synthetic snapshots (analysis_tests), the run-folder
# analysis end to end, and the figure script on a synthetic run (Python with matplotlib).
hvisim_add_gtest(analysis_tests
  SOURCES fragments_test.cpp plate_hole_test.cpp debris_cloud_test.cpp run_analysis_test.cpp
  LIBS hvisim_analysis hvisim_app hvisim_dem)

if(HVISIM_PYTHON)
  add_test(NAME analysis.figures_are_valid_pngs
           COMMAND "${HVISIM_PYTHON}" ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py
                   --script ${PROJECT_SOURCE_DIR}/scripts/figures/make_figures.py)
  set_tests_properties(analysis.figures_are_valid_pngs PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
