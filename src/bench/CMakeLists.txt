# hvisim_bench: the fixed benchmark scenes and the measurement behind `hvisim bench`.
add_library(hvisim_bench bench_scene.cpp bench_run.cpp core_round_trip.cpp)
target_include_directories(hvisim_bench PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(hvisim_bench PUBLIC hvisim_dem hvisim_core hvisim_parallel PRIVATE fmt::fmt OpenMP::OpenMP_CXX Threads::Threads hvisim_warnings)
