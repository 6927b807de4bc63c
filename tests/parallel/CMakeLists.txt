hvisim_add_gtest(parallel_tests SOURCES distributed_engine_test.cpp LIBS hvisim_parallel)

# The MPI tests: one executable, run by mpiexec on 1, 2 and 4 ranks (4 oversubscribed
# on a 2-core machine: correctness only), one OpenMP thread per rank.
if(HVISIM_HAS_MPI)
  add_executable(mpi_determinism_test mpi_determinism_test.cpp)
  target_link_libraries(mpi_determinism_test PRIVATE hvisim_parallel GTest::gtest hvisim_warnings)
  foreach(ranks IN ITEMS 1 2 4)
    add_test(NAME mpi.bitwise_with_${ranks}_ranks
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} --oversubscribe
                     ${MPIEXEC_PREFLAGS} $<TARGET_FILE:mpi_determinism_test> ${MPIEXEC_POSTFLAGS})
    math(EXPR timeout "300 * ${HVISIM_TEST_TIMEOUT_SCALE}")
    # Open MPI refuses to start as root (CI containers) unless told; its shared-memory
    # transport's single-copy mode needs ptrace rights that containers often lack.
    set_tests_properties(mpi.bitwise_with_${ranks}_ranks PROPERTIES
      LABELS "unit;mpi" TIMEOUT ${timeout} PROCESSORS 2
      ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
  add_test(NAME mpi.bench_and_cli_on_2_ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_cli_check.sh $<TARGET_FILE:hvisim> ${MPIEXEC_EXECUTABLE}
                   ${HVISIM_PYTHON})
  add_test(NAME mpi.run_and_resume_on_other_rank_counts
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_check.sh $<TARGET_FILE:hvisim> ${MPIEXEC_EXECUTABLE}
                   ${HVISIM_PYTHON} ${CMAKE_CURRENT_BINARY_DIR}/mpi_run_check)
  set_tests_properties(mpi.run_and_resume_on_other_rank_counts PROPERTIES
    LABELS "unit;mpi" TIMEOUT ${timeout} PROCESSORS 2
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1")
  set_tests_properties(mpi.bench_and_cli_on_2_ranks PROPERTIES
    LABELS "unit;mpi" TIMEOUT ${timeout} PROCESSORS 2
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()
