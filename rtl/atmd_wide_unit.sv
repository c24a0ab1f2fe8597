// SPDX-License-Identifier: Apache-2.0
// The slow path's arithmetic: one signed 64 x 16 multiplier (atmd_wide_mul)
// and the reciprocal whose Newton products run on it (atmd_reciprocal). The
// period meter and the coefficient engine share it (atmd_core lends it to
// the meter between the engine's operations, the engine held meanwhile), so
// the core has one such multiplier, not two.
//
//   start_i, recip_i = 0: p_o = a_i * b_i + bias_i (signed, 128 b exact),
//                         done_o EngineMulClocks - 1 (6) clocks later
//   start_i, recip_i = 1: y_o = 1 / a_i (f_i fraction bits), bad_o,
//                         done_o EngineRecipClocks - 1 (47) clocks later
// Results hold until the next start of their kind; clear_i abandons either.
// The meter's products are unsigned in meaning (a magnitude times a positive
// factor) and fit the signed multiplier: |a b + bias| < 2^126.
`default_nettype none
`include "atmd_assert.svh"

module atmd_wide_unit (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,
  input  logic               start_i,
  input  logic               recip_i,   // with start_i: a reciprocal, else a product
  input  logic signed [63:0] a_i,
  input  logic signed [63:0] b_i,
  input  logic signed [63:0] bias_i,    // 0 <= bias < 2^62
  input  logic        [5:0]  f_i,       // the reciprocal's fraction bits
  output logic               busy_o,
  output logic               done_o,    // one clock, for the operation started last
  output logic       [127:0] p_o,
  output logic signed [63:0] y_o,
  output logic               bad_o
);

  logic recip_q;  // the operation in flight is a reciprocal
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) recip_q <= 1'b0;
    else if (start_i) recip_q <= recip_i;
  end

  logic         rec_busy, rec_done, rec_mul_start, own_mul;
  logic [63:0]  rec_mul_a, rec_mul_b;
  logic         mul_busy, mul_done;
  atmd_reciprocal u_reciprocal (
    .clk_i, .rst_ni, .clear_i, .start_i(start_i && recip_i), .x_i(a_i), .f_i,
    .busy_o(rec_busy), .done_o(rec_done), .y_o, .bad_o,
    .mul_start_o(rec_mul_start), .mul_a_o(rec_mul_a), .mul_b_o(rec_mul_b),
    .mul_done_i(mul_done), .mul_p_i(p_o)
  );

  // The multiplier takes its operands at its start only: the caller's for a
  // product, the reciprocal's for its Newton steps (unbiased).
  assign own_mul = start_i && !recip_i;
  atmd_wide_mul #(.W(64), .Signed(1'b1)) u_mul (
    .clk_i, .rst_ni, .clear_i, .start_i(own_mul || rec_mul_start),
    .a_i(own_mul ? a_i : rec_mul_a), .b_i(own_mul ? b_i : rec_mul_b),
    .bias_i(own_mul ? bias_i : 64'd0), .busy_o(mul_busy), .done_o(mul_done), .p_o
  );

  assign busy_o = rec_busy || mul_busy;
  // A reciprocal's own products end in mul_done too: only its final done counts.
  assign done_o = recip_q ? rec_done : mul_done;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // One operation at a time: a start while one is in flight would abandon it.
  `ATMD_ASSERT(UnitStartWhenIdle, (start_i && !clear_i) |-> !busy_o, clk_i, rst_ni)
  // The reciprocal's products and a caller's never meet: it is busy throughout.
  `ATMD_ASSERT(UnitMulOneUser, !(own_mul && rec_mul_start), clk_i, rst_ni)
  `ATMD_ASSERT(UnitRecipOwnsMul, rec_mul_start |-> rec_busy, clk_i, rst_ni)

endmodule

`default_nettype wire
