# SPDX-License-Identifier: Apache-2.0
file(GLOB ATMD_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(atmd ${ATMD_APP_SOURCES})
target_link_libraries(atmd PRIVATE atmd_hls_host atmd_golden CLI11::CLI11 atmd_warnings)
