hvisim_add_gtest(dem_tests SOURCES interactions_test.cpp neighbor_list_test.cpp engine_test.cpp forces_test.cpp verlet_drift_test.cpp
                 ductile_bond_test.cpp deviatoric_bond_test.cpp sleeping_bodies_test.cpp thread_ranges_test.cpp
                 LIBS hvisim_dem OpenMP::OpenMP_CXX)
