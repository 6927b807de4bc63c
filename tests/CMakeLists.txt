# hvisim_add_gtest(NAME SOURCES ... LIBS ... [LABELS ...] [TIMEOUT s])
# One GoogleTest executable per module; every TEST becomes its own ctest entry.
function(hvisim_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main hvisim_warnings)
  target_compile_definitions(${name} PRIVATE
    HVISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HVISIM_BINARY="$<TARGET_FILE:hvisim>")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(materials)
add_subdirectory(scenario)
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(io)
add_subdirectory(app)
