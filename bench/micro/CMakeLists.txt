# hvisim_microbench: Google Benchmark micro-benchmarks of the engine's kernels
# (README.md in this folder). Skipped when Google Benchmark is not installed
# (Debian/Ubuntu: libbenchmark-dev).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: hvisim_microbench is not built (install libbenchmark-dev)")
  return()
endif()

add_executable(hvisim_microbench kernels_bench.cpp)
target_link_libraries(hvisim_microbench PRIVATE hvisim_dem hvisim_bench benchmark::benchmark_main hvisim_warnings)

# Smoke test: every benchmark runs briefly, so CI notices when one breaks.
# Passive OpenMP waits, as for the GoogleTest suite: tests run two at a time.
if(HVISIM_BUILD_TESTS)
  add_test(NAME microbench_smoke
           COMMAND hvisim_microbench --benchmark_min_time=0.01 --benchmark_filter=.)
  set_tests_properties(microbench_smoke PROPERTIES LABELS unit TIMEOUT 120
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endif()
