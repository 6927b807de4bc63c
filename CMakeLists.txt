cmake_minimum_required(VERSION 3.25)
project(hvisim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Discrete-element simulator of hypervelocity impact")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HVISIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HVISIM_NATIVE "Compile for this machine's CPU (-march=native: AVX2/AVX-512 for the force loops)" ON)
option(HVISIM_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see docs/robustness.md)" OFF)

# Fuzzing instruments every target (coverage feedback, ASan, UBSan); tests/fuzz links the fuzzer itself.
if(HVISIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HVISIM_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++-14 (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The force loops are written for the vectoriser; -march=native lets it use the
# machine's widest vectors and gathers. Results stay bitwise identical across
# thread counts on one machine; across machines with different vector units the
# last bits may differ (docs/performance.md).
if(HVISIM_NATIVE AND NOT HVISIM_BUILD_FUZZERS)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native HVISIM_HAS_MARCH_NATIVE)
  if(HVISIM_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# No errno from sqrt: lets the force loops vectorise (hvisim never reads errno after maths).
add_compile_options(-fno-math-errno)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# MPI is optional: without it the distributed engine (src/parallel) runs on one rank.
option(HVISIM_MPI "Build the distributed engine with MPI when CMake finds it (libopenmpi-dev)" ON)
set(HVISIM_HAS_MPI OFF)
if(HVISIM_MPI AND NOT HVISIM_BUILD_FUZZERS)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(HVISIM_HAS_MPI ON)
  endif()
endif()
message(STATUS "hvisim: distributed engine with MPI: ${HVISIM_HAS_MPI}")
# With MPI, the parallel HDF5 library (libhdf5-openmpi-dev) lets the ranks write each
# output file together (src/parallel/shared_output.hpp); without it rank 0 writes alone.
if(HVISIM_HAS_MPI)
  set(HDF5_PREFER_PARALLEL TRUE)
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
set(HVISIM_HAS_PARALLEL_HDF5 OFF)
if(HVISIM_HAS_MPI AND HDF5_IS_PARALLEL)
  set(HVISIM_HAS_PARALLEL_HDF5 ON)
endif()
if(HDF5_IS_PARALLEL)
  # The parallel library's hdf5.h includes mpi.h.
  if(NOT HVISIM_HAS_MPI)
    message(FATAL_ERROR "the HDF5 found is the parallel library, which needs MPI: configure with MPI "
                        "(-DHVISIM_MPI=ON and libopenmpi-dev) or point HDF5_ROOT at the serial one")
  endif()
  set_property(TARGET hdf5::hdf5 APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
message(STATUS "hvisim: shared output files with parallel HDF5: ${HVISIM_HAS_PARALLEL_HDF5}")

# Warnings for our own targets only.
add_library(hvisim_warnings INTERFACE)
target_compile_options(hvisim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                 -Wno-sign-conversion)

# One library per module; the hvisim executable is a thin CLI on top.
add_subdirectory(src/core)
add_subdirectory(src/materials)
add_subdirectory(src/scenario)
add_subdirectory(src/geometry)
add_subdirectory(src/dem)
add_subdirectory(src/parallel)
add_subdirectory(src/io)
add_subdirectory(src/analysis)
add_subdirectory(src/checkpoint)
add_subdirectory(src/bench)
add_subdirectory(src/calibration)
add_subdirectory(src/empirical)
add_subdirectory(src/study)
add_subdirectory(src/validation)
add_subdirectory(src/app)

if(HVISIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(HVISIM_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

add_subdirectory(bench/micro)
