# io tests: GoogleTest suite (io_tests), an h5py/numpy check of the snapshot format and, where
# ParaView's pvpython is installed, a check that ParaView's Xdmf3 reader opens the series.
hvisim_add_gtest(io_tests
  SOURCES atomic_file_test.cpp energy_log_test.cpp snapshot_writer_test.cpp output_dir_test.cpp
          shared_file_test.cpp
  LIBS hvisim_io hdf5::hdf5)

# Writes the deterministic series of test_series.hpp for the Python checks below.
add_executable(write_test_series write_test_series.cpp)
target_link_libraries(write_test_series PRIVATE hvisim_io hvisim_warnings)

if(HVISIM_PYTHON)
  add_test(NAME io.snapshot_format_h5py
           COMMAND "${HVISIM_PYTHON}" ${CMAKE_CURRENT_SOURCE_DIR}/check_snapshot.py
                   --writer $<TARGET_FILE:write_test_series>)
  set_tests_properties(io.snapshot_format_h5py PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 120)

  # pvpython is looked up when the test runs, so the suite never depends on ParaView.
  add_test(NAME io.snapshot_opens_in_paraview
           COMMAND "${HVISIM_PYTHON}" ${CMAKE_CURRENT_SOURCE_DIR}/check_paraview.py
                   --writer $<TARGET_FILE:write_test_series>)
  set_tests_properties(io.snapshot_opens_in_paraview PROPERTIES LABELS unit SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
