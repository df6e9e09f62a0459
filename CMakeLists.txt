cmake_minimum_required(VERSION 3.21)
project(adhroll VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Every option, before anything uses it. Tests and benchmarks are built by default only when adhroll is the
# top-level project (not when another project adds it with add_subdirectory or FetchContent).
option(ADHROLL_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(ADHROLL_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(ADHROLL_BUILD_GENERATOR "Build adhroll-generate, the table generator" ON)
option(ADHROLL_BUILD_PYTHON "Build the Python module adhroll (pybind11, /usr/bin/python3)" ON)
option(ADHROLL_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only: use the fuzz preset)" OFF)
option(ADHROLL_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(ADHROLL_REQUIRE_LAMMPS "Stop at configure time when no installed LAMMPS is found (CI and the release preset)"
       OFF)

add_library(adhroll_warnings INTERFACE)
target_compile_options(adhroll_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ADHROLL_WARNINGS_AS_ERRORS)
  target_compile_options(adhroll_warnings INTERFACE -Werror)
endif()

# What the library itself needs; every other dependency is found where it is used (CLI11, nlohmann/json,
# Threads, Eigen, Catch2, Google Benchmark).
find_package(Boost REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)  # imported targets hdf5::hdf5, hdf5::hdf5_hl
# xxHash (Debian libxxhash-dev): the table checksums and the spec hash.
find_path(ADHROLL_XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(ADHROLL_XXHASH_LIBRARY NAMES xxhash REQUIRED)

if(ADHROLL_BUILD_TESTS OR ADHROLL_BUILD_FUZZ)  # the fuzz preset's ctest replays the seeds and findings
  enable_testing()
endif()
add_subdirectory(runtime)
add_subdirectory(tools/common)
add_subdirectory(paper)
add_subdirectory(apps)
if(ADHROLL_BUILD_GENERATOR)
  add_subdirectory(generator)
endif()
if(ADHROLL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ADHROLL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ADHROLL_BUILD_TESTS)
  add_subdirectory(examples)  # after tests/ (its consumer-test function) and python/
endif()
# adhroll inside LAMMPS (lammps/README.md), whenever an installed LAMMPS is found (not in the fuzz build), and
# always with ADHROLL_REQUIRE_LAMMPS, so that its tests never skip quietly.
if(ADHROLL_REQUIRE_LAMMPS AND NOT ADHROLL_BUILD_FUZZ)
  find_package(LAMMPS REQUIRED)
else()
  find_package(LAMMPS QUIET)
endif()
if(LAMMPS_FOUND AND NOT ADHROLL_BUILD_FUZZ)
  add_subdirectory(lammps)
endif()
if(ADHROLL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ADHROLL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
