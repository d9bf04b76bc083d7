cmake_minimum_required(VERSION 3.25)
project(nbvscout VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NBVSCOUT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(NBVSCOUT_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(NBVSCOUT_ONBOARD_ONLY "Build only what runs on the robot PC (cross builds)" OFF)
set(NBVSCOUT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Reference data (real SICK logs and floor plans), read in place")

include(cmake/NbvscoutTargets.cmake)
include(cmake/NbvscoutDeps.cmake)

# scripts/fuzz: a clang configuration with only the libFuzzer targets and
# the libraries they fuzz.
option(NBVSCOUT_FUZZ "Build only the libFuzzer targets (clang; see scripts/fuzz)" OFF)
if(NBVSCOUT_FUZZ)
  add_subdirectory(core)
  add_subdirectory(onboard/sick)
  add_subdirectory(offboard_link)
  add_subdirectory(tests/fuzz/libfuzzer)
  return()
endif()

if(NBVSCOUT_BUILD_TESTS)
  enable_testing()
  if(CMAKE_CROSSCOMPILING)
    # The host's libgtest is built for the host: build GoogleTest from
    # Debian's source package (googletest, /usr/src/googletest) for the target.
    set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
    set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
    # Its CMake project defines the GTest::gtest and GTest::gtest_main aliases.
    add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  else()
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
endif()

add_subdirectory(core)  # the shared vocabulary: geometry, angles, CAN frame, scan
add_subdirectory(yaml_config)
add_subdirectory(onboard)
add_subdirectory(hal)
add_subdirectory(offboard_link)
if(NOT NBVSCOUT_ONBOARD_ONLY)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_subdirectory(sim)
  add_subdirectory(offboard)
  if(NBVSCOUT_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
endif()
if(NBVSCOUT_BUILD_TESTS)
  add_subdirectory(tests)
  # Every test executable with a unit-labelled test: scripts/test builds only
  # these in the sanitizer tree, which runs the unit label alone.
  get_property(unit_targets GLOBAL PROPERTY NBVSCOUT_UNIT_TEST_TARGETS)
  add_custom_target(nbvscout_unit_tests DEPENDS ${unit_targets})
endif()
