add_library(hvisim_dem neighbor_list.cpp forces.cpp time_step.cpp simulation.cpp system_builder.cpp bond_pairs.cpp
            verlet_drift.cpp)
target_include_directories(hvisim_dem PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hvisim_dem PUBLIC hvisim_geometry hvisim_materials OpenMP::OpenMP_CXX
                                 PRIVATE fmt::fmt hvisim_warnings)
