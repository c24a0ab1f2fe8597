# SPDX-License-Identifier: Apache-2.0
# Host side of the HLS core (C++20): register packing from the float
# configuration, the core behind the closed loop's controller port, vector
# sets, and the generators of rtl/generated/.
add_library(atmd_hls_host STATIC physical_config.cpp float_compare.cpp word_length_study.cpp
                                 vector_format.cpp vector_scenarios.cpp register_map.cpp
                                 fast_path_program.cpp fast_path_machine.cpp config_bounds.cpp)
# Included as "host/xxx.hpp" from the repository root; hls/ comes with atmd_hls.
target_include_directories(atmd_hls_host PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(atmd_hls_host PUBLIC atmd_hls atmd_golden atmd_units PRIVATE atmd_warnings)
