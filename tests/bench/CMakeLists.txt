# The bench scenes, the measurement of run_bench, process memory, the core-to-core round trip, and
# `hvisim bench` end to end.
hvisim_add_gtest(bench_tests SOURCES bench_test.cpp core_round_trip_test.cpp
                 LIBS hvisim_bench nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
add_dependencies(bench_tests hvisim)
