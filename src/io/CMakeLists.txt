# hvisim_io: snapshot series (HDF5 + XDMF), energy log (CSV) and atomic file writes.
add_library(hvisim_io atomic_file.cpp snapshot_writer.cpp energy_log.cpp)
target_include_directories(hvisim_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_io PRIVATE hdf5::hdf5 fmt::fmt hvisim_warnings)
