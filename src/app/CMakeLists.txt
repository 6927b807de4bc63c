# hvisim_app: the subcommands, as a library so that tests can call them directly.
add_library(hvisim_app run_plan.cpp run_report.cpp prepared_run.cpp progress.cpp check_command.cpp run_command.cpp run_session.cpp run_engine.cpp output_part.cpp
            interrupt.cpp instability_guard.cpp analysis_output.cpp analyze_command.cpp bench_command.cpp materials_command.cpp calibrate_command.cpp
            sweep_command.cpp ballistic_limit_command.cpp validate_command.cpp)
target_include_directories(hvisim_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(hvisim_app PRIVATE HVISIM_VERSION="${PROJECT_VERSION}")
set_source_files_properties(validate_command.cpp PROPERTIES COMPILE_DEFINITIONS HVISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hvisim_app PUBLIC hvisim_dem hvisim_bench hvisim_calibration hvisim_scenario hvisim_io hvisim_checkpoint hvisim_analysis hvisim_study hvisim_empirical hvisim_validation nlohmann_json::nlohmann_json
                                 PRIVATE tomlplusplus::tomlplusplus fmt::fmt OpenMP::OpenMP_CXX hvisim_warnings)

add_executable(hvisim main.cpp)
target_compile_definitions(hvisim PRIVATE HVISIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(hvisim PRIVATE hvisim_app CLI11::CLI11 fmt::fmt hvisim_warnings)
