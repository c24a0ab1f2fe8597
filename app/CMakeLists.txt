# SPDX-License-Identifier: Apache-2.0
file(GLOB ATMD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(atmd ${ATMD_APP_SOURCES})
target_link_libraries(atmd PRIVATE atmd_hls_host atmd_golden CLI11::CLI11 atmd_warnings)

if(ATMD_WITH_RTL)
  # The RTL commands (regress, loop, bench, icarus, and the RTL part of the
  # demo) link the Verilated core (rtl_sim/).
  add_library(atmd_rtl_commands STATIC rtl/rtl_commands.cpp)
  target_link_libraries(atmd_rtl_commands PUBLIC atmd_rtl_core atmd_golden PRIVATE atmd_warnings)
  target_include_directories(atmd_rtl_commands PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # verilated_types.h has an unused parameter; not ours to fix.
  target_compile_options(atmd_rtl_commands PRIVATE -Wno-unused-parameter)
  target_compile_definitions(atmd_rtl_commands PRIVATE ATMD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(atmd PRIVATE atmd_rtl_commands)
  target_compile_definitions(atmd PRIVATE ATMD_WITH_RTL)
endif()
