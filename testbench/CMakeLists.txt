# SPDX-License-Identifier: Apache-2.0
# Verilator benches: each RTL block against the HLS model, bit for bit, and
# the whole core (rtl_sim/) against it. Verilator and the RTL source lists:
# cmake/RtlSources.cmake.

# The block benches Verilate their own block; rtl_sim/ lends them its
# harness (verilator_harness.hpp) only.
set(ATMD_HARNESS_INCLUDE ${CMAKE_SOURCE_DIR}/rtl_sim)

add_executable(rtl_blocks_test rtl_blocks_test.cpp)
target_link_libraries(rtl_blocks_test PRIVATE atmd_hls_host GTest::gtest_main)
target_include_directories(rtl_blocks_test PRIVATE ${ATMD_HARNESS_INCLUDE})
# The reciprocal has no multiplier of its own (its parent lends one): its
# bench's top gives it one, as the period meter and the engine do.
verilate(rtl_blocks_test SOURCES ${ATMD_RECIPROCAL_RTL} ${CMAKE_CURRENT_SOURCE_DIR}/atmd_reciprocal_bench.sv
         TOP_MODULE atmd_reciprocal_bench PREFIX Vatmd_reciprocal VERILATOR_ARGS ${ATMD_VERILATOR_ARGS})
verilate(rtl_blocks_test SOURCES ${CMAKE_SOURCE_DIR}/rtl/atmd_strobe.sv
         TOP_MODULE atmd_strobe PREFIX Vatmd_strobe VERILATOR_ARGS ${ATMD_VERILATOR_ARGS})
verilate(rtl_blocks_test SOURCES ${CMAKE_SOURCE_DIR}/rtl/atmd_reference_prefilter.sv
         TOP_MODULE atmd_reference_prefilter PREFIX Vatmd_reference_prefilter
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS})
verilate(rtl_blocks_test SOURCES ${CMAKE_SOURCE_DIR}/rtl/atmd_sensor_monitor.sv
         TOP_MODULE atmd_sensor_monitor PREFIX Vatmd_sensor_monitor
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS})
gtest_discover_tests(rtl_blocks_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl)

add_executable(rtl_fast_path_test rtl_fast_path_test.cpp)
target_link_libraries(rtl_fast_path_test PRIVATE atmd_hls_host GTest::gtest_main)
target_include_directories(rtl_fast_path_test PRIVATE ${ATMD_HARNESS_INCLUDE})
verilate(rtl_fast_path_test SOURCES ${ATMD_FAST_PATH_RTL}
         TOP_MODULE atmd_fast_path PREFIX Vatmd_fast_path
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE})
gtest_discover_tests(rtl_fast_path_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

add_executable(rtl_period_meter_test rtl_period_meter_test.cpp)
target_link_libraries(rtl_period_meter_test PRIVATE atmd_hls_host GTest::gtest_main)
target_include_directories(rtl_period_meter_test PRIVATE ${ATMD_HARNESS_INCLUDE})
verilate(rtl_period_meter_test
         SOURCES ${ATMD_WIDE_UNIT_RTL} ${CMAKE_SOURCE_DIR}/rtl/atmd_period_meter.sv
                 ${CMAKE_CURRENT_SOURCE_DIR}/atmd_period_meter_bench.sv
         TOP_MODULE atmd_period_meter_bench PREFIX Vatmd_period_meter
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS})
gtest_discover_tests(rtl_period_meter_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

add_executable(rtl_coefficient_engine_test rtl_coefficient_engine_test.cpp)
target_link_libraries(rtl_coefficient_engine_test PRIVATE atmd_hls_host GTest::gtest_main)
target_include_directories(rtl_coefficient_engine_test PRIVATE ${ATMD_HARNESS_INCLUDE})
verilate(rtl_coefficient_engine_test
         SOURCES ${ATMD_PKG_RTL} ${ATMD_WIDE_UNIT_RTL} ${CMAKE_SOURCE_DIR}/rtl/atmd_ram_1r1w.sv
                 ${CMAKE_SOURCE_DIR}/rtl/atmd_coefficient_engine.sv
                 ${CMAKE_CURRENT_SOURCE_DIR}/atmd_coefficient_engine_bench.sv
         TOP_MODULE atmd_coefficient_engine_bench PREFIX Vatmd_coefficient_engine
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE})
gtest_discover_tests(rtl_coefficient_engine_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

# The self-tuner against hls/tuner.hpp, on replays of the HLS core's closed
# loop and on random stimuli.
add_executable(rtl_tuner_test rtl_tuner_test.cpp)
target_link_libraries(rtl_tuner_test PRIVATE atmd_hls_host GTest::gtest_main)
target_include_directories(rtl_tuner_test PRIVATE ${ATMD_HARNESS_INCLUDE})
verilate(rtl_tuner_test SOURCES ${ATMD_TUNER_RTL} TOP_MODULE atmd_tuner PREFIX Vatmd_tuner
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE})
gtest_discover_tests(rtl_tuner_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 600)

# The core's settled test and slew (atmd_tuner_slew) against hls/atmd_core.hpp.
add_executable(rtl_tuner_slew_test rtl_tuner_slew_test.cpp)
target_link_libraries(rtl_tuner_slew_test PRIVATE atmd_hls_host GTest::gtest_main)
target_include_directories(rtl_tuner_slew_test PRIVATE ${ATMD_HARNESS_INCLUDE})
verilate(rtl_tuner_slew_test SOURCES ${ATMD_WIDE_UNIT_RTL} ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_sqrt.sv
         ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_slew.sv TOP_MODULE atmd_tuner_slew PREFIX Vatmd_tuner_slew
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE})
gtest_discover_tests(rtl_tuner_slew_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 600)

# The whole core: atmd_rtl_core (rtl_sim/).
add_executable(rtl_core_vectors_test rtl_core_vectors_test.cpp)
target_link_libraries(rtl_core_vectors_test PRIVATE atmd_rtl_core GTest::gtest_main)
target_compile_definitions(rtl_core_vectors_test PRIVATE ATMD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rtl_core_vectors_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 1800)

add_executable(rtl_config_bounds_test rtl_config_bounds_test.cpp)
target_link_libraries(rtl_config_bounds_test PRIVATE atmd_rtl_core atmd_golden GTest::gtest_main)
gtest_discover_tests(rtl_config_bounds_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

add_executable(rtl_axil_test rtl_axil_test.cpp)
target_link_libraries(rtl_axil_test PRIVATE atmd_rtl_core atmd_golden GTest::gtest_main)
gtest_discover_tests(rtl_axil_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

add_executable(rtl_pins_test rtl_pins_test.cpp)
target_link_libraries(rtl_pins_test PRIVATE atmd_rtl_core atmd_golden GTest::gtest_main)
verilate(rtl_pins_test SOURCES ${ATMD_CORE_RTL} TOP_MODULE atmd_core PREFIX Vatmd_core_sync
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE} -GStrobeSync=1 -GTracePorts=0)
gtest_discover_tests(rtl_pins_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

add_executable(rtl_differential_test rtl_differential_test.cpp)
target_link_libraries(rtl_differential_test PRIVATE atmd_rtl_core atmd_golden GTest::gtest_main)
gtest_discover_tests(rtl_differential_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 1800)

add_executable(rtl_fault_loop_test rtl_fault_loop_test.cpp)
target_link_libraries(rtl_fault_loop_test PRIVATE atmd_rtl_core atmd_golden GTest::gtest_main)
gtest_discover_tests(rtl_fault_loop_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 1800)

# The self-tuner in the RTL core, in closed loop beside the HLS core, and its
# AXI4-Lite commands against core_tuner_* (the same Verilated core).
add_executable(rtl_tuner_loop_test rtl_tuner_loop_test.cpp)
target_link_libraries(rtl_tuner_loop_test PRIVATE atmd_rtl_core atmd_golden GTest::gtest_main)
gtest_discover_tests(rtl_tuner_loop_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)

# Icarus Verilog, the second simulator, on 12 000 periods of the same vectors
# (through atmd rtl icarus, so only when atmd has its rtl commands). Interpreted,
# it runs at about 25-50 periods/s: this CI length keeps it off the critical
# path of ctest; the 60 000-period run is `atmd rtl icarus --periods 20000` (doc/verification.md).
find_program(IVERILOG iverilog)
if(IVERILOG AND ATMD_WITH_RTL)
  add_test(NAME RtlIcarus.SameVectorsPass
           COMMAND atmd rtl icarus --scenarios smoke,smoke-events,frequency-steps --periods 4000
                   --out ${CMAKE_CURRENT_BINARY_DIR}/icarus --no-progress)
  set_tests_properties(RtlIcarus.SameVectorsPass PROPERTIES LABELS rtl TIMEOUT 1500)
endif()

# Yosys 0.23 reads a narrower SystemVerilog than Verilator (no `return`, no
# import: package names are qualified): every rtl/*.sv must elaborate under it
# (synthesis: scripts/synth.sh).
find_program(YOSYS yosys)
if(YOSYS)
  file(GLOB ATMD_RTL_ALL CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/rtl/*.sv)
  list(PREPEND ATMD_RTL_ALL ${ATMD_PKG_RTL})
  list(JOIN ATMD_RTL_ALL " " ATMD_RTL_ALL_STR)
  add_test(NAME RtlYosys.ElaboratesTheCore
           COMMAND ${YOSYS} -q -p "read_verilog -sv -I${CMAKE_SOURCE_DIR}/rtl -I${CMAKE_SOURCE_DIR}/rtl/generated ${ATMD_RTL_ALL_STR}; hierarchy -check -top atmd_core")
  set_tests_properties(RtlYosys.ElaboratesTheCore PROPERTIES LABELS rtl TIMEOUT 600)
  # The AXI port's properties by induction: the channel stage and the
  # register block (about 30 s together since the shadow is decoded per word).
  add_test(NAME RtlFormal.AxilPortProvenByInduction
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/formal.sh)
  set_tests_properties(RtlFormal.AxilPortProvenByInduction PROPERTIES LABELS rtl TIMEOUT 600)
endif()

# The soak (scripts/soak.sh), not in CI: its own model, traced and -O3.
add_executable(atmd-soak EXCLUDE_FROM_ALL soak_main.cpp ${CMAKE_SOURCE_DIR}/rtl_sim/rtl_core.cpp)
target_link_libraries(atmd-soak PRIVATE atmd_hls_host atmd_golden Threads::Threads)
target_include_directories(atmd-soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ATMD_HARNESS_INCLUDE})
verilate(atmd-soak SOURCES ${ATMD_CORE_RTL} TOP_MODULE atmd_core PREFIX Vatmd_core TRACE_FST
         VERILATOR_ARGS ${ATMD_VERILATOR_ARGS} ${ATMD_RTL_INCLUDE} -O3)

add_executable(rtl_driver_test rtl_driver_test.cpp)
target_link_libraries(rtl_driver_test PRIVATE atmd_rtl_core atmd_driver GTest::gtest_main)
target_compile_definitions(rtl_driver_test PRIVATE ATMD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rtl_driver_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl TIMEOUT 900)
