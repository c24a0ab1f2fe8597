# SPDX-License-Identifier: Apache-2.0
# One place for the warning flags every project target uses.
add_library(atmd_warnings INTERFACE)
target_compile_options(atmd_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The HLS sources' directives and loop labels: hls/CMakeLists.txt silences them, but its
  # flags come before the -Wall above, which in clang (not GCC) turns them back on. SHELL:
  # keeps CMake's de-duplication from dropping this later copy.
  target_compile_options(atmd_warnings INTERFACE "SHELL:-Wno-unknown-pragmas -Wno-unused-label")
endif()
