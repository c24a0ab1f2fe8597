# SPDX-License-Identifier: Apache-2.0
# The HLS core: synthesizable C++14.

# Compile-only check that the fixed-point header is strict, warning-free C++14.
add_library(atmd_hls_cxx14_check OBJECT fixed/cxx14_check.cpp)
set_target_properties(atmd_hls_cxx14_check PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON
                                                      CXX_EXTENSIONS OFF)
target_include_directories(atmd_hls_cxx14_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atmd_hls_cxx14_check PRIVATE atmd_warnings)
target_compile_options(atmd_hls_cxx14_check PRIVATE -Werror)

# The synthesizable core: C++14 exactly as an HLS tool compiles it.
add_library(atmd_hls STATIC atmd_core.cpp)
set_target_properties(atmd_hls PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(atmd_hls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atmd_hls PRIVATE atmd_warnings)
# Loop labels name loops for HLS directives; unused by plain g++.
# HLS pragmas are directives for the HLS tool; plain g++ ignores them.
target_compile_options(atmd_hls PUBLIC -Wno-unused-label -Wno-unknown-pragmas)

# The self-tuner (tuner.hpp, run by the core): check it compiles as strict, warning-free C++14
# on its own.
add_library(atmd_hls_tuner_check OBJECT tuner_check.cpp)
set_target_properties(atmd_hls_tuner_check PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON
                                                      CXX_EXTENSIONS OFF)
target_include_directories(atmd_hls_tuner_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atmd_hls_tuner_check PRIVATE atmd_warnings)
target_compile_options(atmd_hls_tuner_check PRIVATE -Werror -Wno-unused-label -Wno-unknown-pragmas)
