# hvisim_parallel: the distributed engine (domain decomposition, ghosts, migration).
# Built with MPI when CMake finds it (HVISIM_HAS_MPI); without, the same code runs
# on a single rank.
add_library(hvisim_parallel communicator.cpp domain_decomposition.cpp particle_record.cpp
            distributed_simulation.cpp distributed_bisection.cpp shared_output.cpp)
target_include_directories(hvisim_parallel PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_parallel PUBLIC hvisim_dem hvisim_io PRIVATE hvisim_core fmt::fmt hvisim_warnings)
if(HVISIM_HAS_MPI)
  target_link_libraries(hvisim_parallel PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hvisim_parallel PUBLIC HVISIM_HAS_MPI)
endif()
if(HVISIM_HAS_PARALLEL_HDF5)
  target_compile_definitions(hvisim_parallel PRIVATE HVISIM_HAS_PARALLEL_HDF5)
endif()
