// SPDX-License-Identifier: Apache-2.0
// The reciprocal with a multiplier of its own, as its users (period meter,
// coefficient engine) give it one: the top of the reciprocal's Verilator
// bench (rtl_blocks_test), with the ports the reciprocal had before its
// multiplier moved to its parent.
`default_nettype none

module atmd_reciprocal_bench (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,
  input  logic               start_i,
  input  logic signed [63:0] x_i,
  input  logic        [5:0]  f_i,
  output logic               busy_o,
  output logic               done_o,
  output logic signed [63:0] y_o,
  output logic               bad_o
);

  logic         mul_start, mul_done;
  logic [63:0]  mul_a, mul_b;
  logic [127:0] mul_p;

  atmd_reciprocal u_reciprocal (
    .clk_i, .rst_ni, .clear_i, .start_i, .x_i, .f_i, .busy_o, .done_o, .y_o, .bad_o,
    .mul_start_o(mul_start), .mul_a_o(mul_a), .mul_b_o(mul_b), .mul_done_i(mul_done),
    .mul_p_i(mul_p)
  );

  /* verilator lint_off PINCONNECTEMPTY */
  atmd_wide_mul #(.W(64)) u_mul (
    .clk_i, .rst_ni, .clear_i, .start_i(mul_start), .a_i(mul_a), .b_i(mul_b), .bias_i('0),
    .busy_o(), .done_o(mul_done), .p_o(mul_p)
  );
  /* verilator lint_on PINCONNECTEMPTY */

endmodule

`default_nettype wire
