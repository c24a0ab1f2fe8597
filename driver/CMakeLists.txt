# SPDX-License-Identifier: Apache-2.0
# The host driver (C99): the unit conversion (also linked by the golden
# model and the host packing code), the register-map driver, and the Linux
# back end with its example. Built with -std=c99 -pedantic so that nothing
# beyond C99 creeps in.
set(ATMD_C99_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes -Werror)

add_library(atmd_units STATIC src/atmd_units.c)
target_include_directories(atmd_units PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(atmd_units PUBLIC m)

add_library(atmd_driver STATIC src/atmd_driver.c)
target_include_directories(atmd_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              ${CMAKE_CURRENT_SOURCE_DIR}/generated
                                              ${CMAKE_CURRENT_SOURCE_DIR}/backends)
target_link_libraries(atmd_driver PUBLIC atmd_units)

add_library(atmd_driver_linux STATIC backends/atmd_linux.c)
target_link_libraries(atmd_driver_linux PUBLIC atmd_driver)

add_executable(atmd_example examples/atmd_example.c)
target_link_libraries(atmd_example PRIVATE atmd_driver_linux)

foreach(t atmd_units atmd_driver atmd_driver_linux atmd_example)
  set_target_properties(${t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${t} PRIVATE ${ATMD_C99_FLAGS})
endforeach()
