// SPDX-License-Identifier: Apache-2.0
// Simple dual-port RAM, one write and one registered read port with a read
// enable (the word read holds until the next enabled read), no reset: the
// form Yosys and the vendor tools infer as block RAM (iCE40 EBR, Xilinx
// RAMB18 or distributed RAM). A read in the clock of a write to the same
// address returns the old word; the fast path's program never does that
// (host/fast_path_program.cpp checks it), nor do the configuration's
// users (atmd_axil_regs, atmd_config_store, atmd_coefficient_engine).
`default_nettype none
`include "atmd_assert.svh"

module atmd_ram_1r1w #(
  parameter int Words = 64,
  parameter int Width = 16,
  localparam int AddrW = $clog2(Words)
) (
  input  logic             clk_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] waddr_i,
  input  logic [Width-1:0] wdata_i,
  input  logic             re_i,
  input  logic [AddrW-1:0] raddr_i,
  output logic [Width-1:0] rdata_o
);

  logic [Width-1:0] mem_q [Words];

  always_ff @(posedge clk_i) begin
    if (we_i) mem_q[waddr_i] <= wdata_i;
    if (re_i) rdata_o <= mem_q[raddr_i];
  end

  // Assertions (simulation only: atmd_assert.svh); the RAM has no reset.
  // A write outside the array would be dropped (Words not a power of two).
  `ATMD_ASSERT(RamWriteInRange, we_i |-> 32'(waddr_i) < Words, clk_i, 1'b1)
  // The write enable is never X (a 4-state simulator's check).
  `ATMD_ASSERT_KNOWN(RamWeKnown, we_i, clk_i, 1'b1)

endmodule

`default_nettype wire
