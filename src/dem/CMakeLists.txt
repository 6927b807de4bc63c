add_library(hvisim_dem INTERFACE)
