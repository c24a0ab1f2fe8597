# The HLS core: synthesizable C++14.

# Compile-only check that the fixed-point header is strict, warning-free C++14.
add_library(atmd_hls_cxx14_check OBJECT fixed/cxx14_check.cpp)
set_target_properties(atmd_hls_cxx14_check PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON
                                                      CXX_EXTENSIONS OFF)
target_include_directories(atmd_hls_cxx14_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(atmd_hls_cxx14_check PRIVATE atmd_warnings)
target_compile_options(atmd_hls_cxx14_check PRIVATE -Werror)
