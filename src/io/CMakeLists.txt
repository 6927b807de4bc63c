# hvisim_io: snapshot series (HDF5 + XDMF) and its reader, energy log (CSV) and atomic file writes, output folder check.
add_library(hvisim_io atomic_file.cpp hdf5_file.cpp shared_file.cpp snapshot_writer.cpp snapshot_reader.cpp energy_log.cpp
                      output_dir.cpp)
target_include_directories(hvisim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_io PUBLIC hdf5::hdf5 PRIVATE fmt::fmt hvisim_warnings)
