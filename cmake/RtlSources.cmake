# SPDX-License-Identifier: Apache-2.0
# Verilator and the RTL source lists, shared by rtl_sim/ (the whole core) and
# the block benches in testbench/; included from the top level so both see them.
find_package(verilator REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)

# --assert -DATMD_ASSERT_ON: the RTL's invariants (rtl/atmd_assert.svh) are
# checked in every Verilated model; a failing one aborts the process (a failed test).
set(ATMD_VERILATOR_ARGS -Wall -Wno-fatal --x-assign unique --x-initial unique
    -I${CMAKE_SOURCE_DIR}/rtl --assert -DATMD_ASSERT_ON)
set(ATMD_RTL_INCLUDE -I${CMAKE_SOURCE_DIR}/rtl/generated ${CMAKE_SOURCE_DIR}/rtl/lint_waivers.vlt)
# The generated package goes first: the modules after it name its constants.
set(ATMD_PKG_RTL ${CMAKE_SOURCE_DIR}/rtl/generated/atmd_pkg.sv)
set(ATMD_RECIPROCAL_RTL ${CMAKE_SOURCE_DIR}/rtl/atmd_wide_mul.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_reciprocal.sv)
# The slow path's shared multiplier and reciprocal (period meter, coefficient engine).
set(ATMD_WIDE_UNIT_RTL ${ATMD_RECIPROCAL_RTL} ${CMAKE_SOURCE_DIR}/rtl/atmd_wide_unit.sv)
# The self-tuner: its own wide unit, the sine ROM, the
# square root and the table RAM.
set(ATMD_TUNER_RTL
    ${ATMD_WIDE_UNIT_RTL} ${CMAKE_SOURCE_DIR}/rtl/atmd_ram_1r1w.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_sine.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_sqrt.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner.sv)
set(ATMD_FAST_PATH_RTL
    ${CMAKE_SOURCE_DIR}/rtl/atmd_ram_1r1w.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_mac.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_control_window.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_fast_path.sv)
set(ATMD_CORE_RTL
    ${ATMD_PKG_RTL} ${ATMD_WIDE_UNIT_RTL} ${CMAKE_SOURCE_DIR}/rtl/atmd_period_meter.sv
    ${ATMD_FAST_PATH_RTL}
    ${CMAKE_SOURCE_DIR}/rtl/atmd_coefficient_engine.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_config_store.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_axil_skid.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_axil_regs.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_reference_prefilter.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_sensor_monitor.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_reset_sync.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_sine.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_sqrt.sv
    ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_tuner_slew.sv ${CMAKE_SOURCE_DIR}/rtl/atmd_core.sv)
