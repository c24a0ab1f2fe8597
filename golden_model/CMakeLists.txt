# SPDX-License-Identifier: Apache-2.0
# The golden model: plants, sensors, float controller, analysis, scenarios,
# identification and file I/O. Every .cpp under this folder is part of it.
file(GLOB_RECURSE ATMD_GOLDEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(atmd_golden STATIC ${ATMD_GOLDEN_SOURCES})
target_include_directories(atmd_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atmd_golden PUBLIC atmd_units Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE atmd_warnings)
