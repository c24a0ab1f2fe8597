// SPDX-License-Identifier: Apache-2.0
// Runtime invariants of the RTL, checked in simulation only (the idea of
// lowRISC's prim_assert.sv, written for this core). With ATMD_ASSERT_ON
// defined (the Verilator benches: --assert -DATMD_ASSERT_ON) each macro is a
// labelled concurrent assertion; without it (Yosys, Icarus, lint.sh) each
// expands to nothing, so tools without SVA never see one.
//
//   `ATMD_ASSERT(Name, prop, clk, rst_n)        prop holds at every rising
//                                               edge of clk while rst_n is high
//   `ATMD_ASSERT_NEVER(Name, prop, clk, rst_n)  prop is never true there
//   `ATMD_ASSERT_KNOWN(Name, sig, clk, rst_n)   sig has no X or Z bit there (a
//                                               4-state simulator; always true
//                                               in Verilator's 2-state model)
//   `ATMD_ASSERT_INIT(Name, prop)               an elaboration-time constant
//                                               condition, checked at time 0
//
// No semicolon after a use (the expansion ends with one, or is empty). A
// failing assertion prints the name and the property's text and stops the
// simulation ($error: Verilator's model aborts the process, a test failure).
// A block without a reset passes 1'b1 as rst_n. Code that only an assertion
// reads (a delayed copy, say) goes under `ifdef ATMD_ASSERT_ON.
`ifndef ATMD_ASSERT_SVH
`define ATMD_ASSERT_SVH

`ifdef ATMD_ASSERT_ON

// To the Verilator linter, disable iff reads the (asynchronous) reset
// synchronously: its SYNCASYNCNET warning is waived for the assertion.
`define ATMD_ASSERT(name, prop, clk, rst_n) \
  /* verilator lint_off SYNCASYNCNET */ \
  name: assert property (@(posedge clk) disable iff (!(rst_n)) (prop)) \
    else $error("ATMD_ASSERT %s violated: %s", `"name`", `"prop`"); \
  /* verilator lint_on SYNCASYNCNET */

`define ATMD_ASSERT_NEVER(name, prop, clk, rst_n) \
  `ATMD_ASSERT(name, !(prop), clk, rst_n)

`define ATMD_ASSERT_KNOWN(name, sig, clk, rst_n) \
  `ATMD_ASSERT(name, !$isunknown(sig), clk, rst_n)

`define ATMD_ASSERT_INIT(name, prop) \
  initial begin : name \
    assert (prop) else $fatal(1, "ATMD_ASSERT_INIT %s violated: %s", `"name`", `"prop`"); \
  end

`else

`define ATMD_ASSERT(name, prop, clk, rst_n)
`define ATMD_ASSERT_NEVER(name, prop, clk, rst_n)
`define ATMD_ASSERT_KNOWN(name, sig, clk, rst_n)
`define ATMD_ASSERT_INIT(name, prop)

`endif

`endif  // ATMD_ASSERT_SVH
