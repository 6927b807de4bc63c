add_library(hvisim_scenario scenario_loader.cpp)
target_include_directories(hvisim_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_scenario PUBLIC hvisim_core hvisim_materials PRIVATE tomlplusplus::tomlplusplus fmt::fmt hvisim_warnings)
