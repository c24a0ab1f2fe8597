# SPDX-License-Identifier: Apache-2.0
# One GoogleTest executable per test file; ctest discovers every case.
include(GoogleTest)
file(GLOB ATMD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT ATMD_FIXED_POINT_TEST)
  list(FILTER ATMD_TEST_SOURCES EXCLUDE REGEX "/fixed_point_test\\.cpp$")
endif()
foreach(src IN LISTS ATMD_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE atmd_hls_host atmd_golden GTest::gtest_main atmd_warnings)
  target_compile_definitions(${name} PRIVATE ATMD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden TIMEOUT 900)
endforeach()
# The C driver, with its Linux back end.
target_link_libraries(driver_test PRIVATE atmd_driver_linux)

if(TARGET fixed_point_test)
  # fixed_point_test checks hls/fixed against SystemC's sc_fixed (libsystemc-dev). Only the
  # datatypes are used, no simulation; the library still wants an sc_main, which the test defines.
  # C++17 because the library was built with it and its headers check the API version.
  find_path(SYSTEMC_INCLUDE_DIR NAMES systemc)
  find_library(SYSTEMC_LIBRARY NAMES systemc)
  if(NOT SYSTEMC_INCLUDE_DIR OR NOT SYSTEMC_LIBRARY)
    message(FATAL_ERROR "fixed_point_test needs SystemC (apt-get install libsystemc-dev)")
  endif()
  set_target_properties(fixed_point_test PROPERTIES CXX_STANDARD 17)
  target_include_directories(fixed_point_test SYSTEM PRIVATE ${SYSTEMC_INCLUDE_DIR})
  target_include_directories(fixed_point_test PRIVATE ${CMAKE_SOURCE_DIR}/hls)
  target_compile_definitions(fixed_point_test PRIVATE SC_INCLUDE_FX)
  target_link_libraries(fixed_point_test PRIVATE ${SYSTEMC_LIBRARY})

  # Unsupported features must fail to compile, with our message where there is one.
  function(atmd_fixed_point_compile_fail name number pattern)
    add_test(NAME FixedPointCompileFail.${name}
             COMMAND ${CMAKE_CXX_COMPILER} -std=c++14 -fsyntax-only -I${CMAKE_SOURCE_DIR}/hls
                     -DATMD_FIXED_POINT_COMPILE_FAIL=${number} -x c++
                     ${CMAKE_CURRENT_SOURCE_DIR}/fixed_point_test.cpp)
    set_tests_properties(FixedPointCompileFail.${name} PROPERTIES PASS_REGULAR_EXPRESSION
                         "${pattern}" LABELS golden)
  endfunction()
  atmd_fixed_point_compile_fail(SaturationBits 1 "saturation bits N != 0 are not implemented")
  atmd_fixed_point_compile_fail(UnsignedWrapSm 2 "AP_WRAP_SM needs a signed type")
  atmd_fixed_point_compile_fail(TooWide 3 "wider than 128 bits")
  atmd_fixed_point_compile_fail(
    FloatArithmetic 4 "no match for [^ ]+operator[*]|invalid operands to binary expression")
endif()

if(TARGET bad_input_test)
  # The CLI cases run the real atmd binary: build it first and pass its path.
  add_dependencies(bad_input_test atmd)
  target_compile_definitions(bad_input_test PRIVATE ATMD_BINARY="$<TARGET_FILE:atmd>")
endif()
