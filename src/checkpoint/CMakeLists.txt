# hvisim_checkpoint: versioned HDF5 checkpoints of a run (state, bonds, counters, scenario).
add_library(hvisim_checkpoint checkpoint.cpp)
target_include_directories(hvisim_checkpoint PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_checkpoint PUBLIC hvisim_dem PRIVATE hvisim_io hvisim_core fmt::fmt hvisim_warnings)
