# Sanitizer builds (preset asan-ubsan) run the same tests 5-10 times slower: every timeout is
# scaled by this factor there, so that a test's limit guards against a hang, not against ASan.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(HVISIM_TEST_TIMEOUT_SCALE 3)
else()
  set(HVISIM_TEST_TIMEOUT_SCALE 1)
endif()

# hvisim_add_gtest(NAME SOURCES ... LIBS ... [LABEL label] [TIMEOUT s]); the label defaults to "unit".
# One GoogleTest executable per module; every TEST becomes its own ctest entry.
function(hvisim_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT;LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main hvisim_warnings)
  target_compile_definitions(${name} PRIVATE
    HVISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HVISIM_BINARY="$<TARGET_FILE:hvisim>")
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * ${HVISIM_TEST_TIMEOUT_SCALE}")
  # Passive OpenMP waits: tests run two at a time on two cores, and spinning threads
  # of one test would starve the other.
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
                       DISCOVERY_TIMEOUT 60)
endfunction()

# The Python checks need h5py and numpy: prefer an interpreter that has them (a pyenv python on
# PATH may not see Debian's python3-h5py). Without one the tests report SKIP (exit code 77).
find_package(Python3 COMPONENTS Interpreter)
set(_hvisim_python "")
foreach(_candidate IN ITEMS ${Python3_EXECUTABLE} /usr/bin/python3)
  if(NOT _hvisim_python AND EXISTS "${_candidate}")
    execute_process(COMMAND "${_candidate}" -c "import h5py, numpy" RESULT_VARIABLE _status
                    OUTPUT_QUIET ERROR_QUIET)
    if(_status EQUAL 0)
      set(_hvisim_python "${_candidate}")
    endif()
  endif()
endforeach()
if(NOT _hvisim_python)
  set(_hvisim_python "${Python3_EXECUTABLE}")
endif()
set(HVISIM_PYTHON "${_hvisim_python}" CACHE FILEPATH "Python with h5py and numpy for the Python checks")

add_subdirectory(materials)
add_subdirectory(scenario)
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(io)
add_subdirectory(checkpoint)
add_subdirectory(app)
add_subdirectory(study)
add_subdirectory(validation)
add_subdirectory(analysis)
add_subdirectory(calibration)
add_subdirectory(bench)
add_subdirectory(empirical)
add_subdirectory(parallel)
