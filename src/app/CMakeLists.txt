add_executable(hvisim main.cpp)
target_link_libraries(hvisim PRIVATE hvisim_warnings)
