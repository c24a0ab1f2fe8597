# SPDX-License-Identifier: Apache-2.0
# The whole core, Verilated once into a library shared by the RTL tests
# (testbench/) and the atmd CLI's rtl commands (regression, RTL in the loop,
# benchmark): the RtlCore wrapper, the regression runner, the vector writer.
set(ATMD_CORE_COVERAGE)
if(ATMD_RTL_COVERAGE)
  set(ATMD_CORE_COVERAGE --coverage-line --coverage-toggle)
endif()
add_library(atmd_rtl_core STATIC rtl_core.cpp rtl_regression.cpp sim_vectors.cpp)
target_link_libraries(atmd_rtl_core PUBLIC atmd_hls_host)
target_include_directories(atmd_rtl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
verilate(atmd_rtl_core SOURCES ${ATMD_CORE_RTL} TOP_MODULE atmd_core PREFIX Vatmd_core TRACE_FST
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE} -O3 ${ATMD_CORE_COVERAGE})
