# hvisim_core: small building blocks shared by every module (units of measure).
add_library(hvisim_core units.cpp)
target_include_directories(hvisim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_core PRIVATE fmt::fmt hvisim_warnings)
