# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(atmd_core VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ATMD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ATMD_BUILD_TESTS "Build the unit tests" ON)
option(ATMD_BUILD_RTL_BENCHES "Build the Verilator benches (testbench/) with the tests" ON)
option(ATMD_WITH_RTL "The atmd CLI includes the Verilated core and its rtl commands" ON)
option(ATMD_RTL_COVERAGE "Verilate the core with line and toggle coverage (scripts/rtl_coverage.sh)" OFF)
option(ATMD_FIXED_POINT_TEST "Build tests/fixed_point_test.cpp (the longest compile by far)" ON)
option(ATMD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; see scripts/fuzz.sh)" OFF)

include(cmake/Warnings.cmake)
if(ATMD_SANITIZE)
  # UBSan is fatal (-fno-sanitize-recover): a report must fail the test, not scroll by.
  # GCC leaves float-cast-overflow out of "undefined" (clang includes it); a double
  # beyond an integer's range converted to it is exactly what bad input produces.
  set(ATMD_SANITIZERS address,undefined,float-cast-overflow)
  add_compile_options(-fsanitize=${ATMD_SANITIZERS} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ATMD_SANITIZERS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC's flow analysis gives false positives on instrumented code (std::regex, std::function).
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(ATMD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ATMD_FUZZ needs clang for libFuzzer: cmake --preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

# The driver first: its unit conversion (C) is the golden model's and the host's too.
add_subdirectory(driver)
add_subdirectory(golden_model)
add_subdirectory(hls)
add_subdirectory(host)
# The Verilated core (rtl_sim/) serves atmd's rtl commands and the benches,
# whichever of them this build has.
if(ATMD_WITH_RTL OR (ATMD_BUILD_TESTS AND ATMD_BUILD_RTL_BENCHES))
  include(cmake/RtlSources.cmake)
  add_subdirectory(rtl_sim)
endif()
add_subdirectory(app)
if(ATMD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ATMD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  if(ATMD_BUILD_RTL_BENCHES)
    add_subdirectory(testbench)
  endif()
endif()
