// SPDX-License-Identifier: Apache-2.0
// The coefficient engine with the shared unit and a stand-in for the period
// meter, the unit's other user: the top of the engine's Verilator bench
// (rtl_coefficient_engine_test). While lend_i is high the stand-in asks for
// the unit as the meter does (atmd_core's grant: at the engine's next
// operation boundary) and runs products on it back to back, so that the
// engine sees the unit's done and result move while it is held; held_o is
// the grant (the engine stands still in that clock).
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_coefficient_engine_bench (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      start_i,
  input  logic signed [39:0]        fe_i,
  input  logic signed [63:0]        corr_stiff_i,
  input  logic signed [63:0]        corr_beta_i,
  input  logic [`ATMD_CFG_BITS-1:0] cfg_i,
  input  logic                      cfg_we_i,
  input  logic [6:0]                cfg_word_i,
  input  logic [31:0]               cfg_wdata_i,
  input  logic                      cfg_swap_i,
  input  logic                      lend_i,
  output logic                      held_o,
  output logic                      busy_o,
  output logic        [15:0]        cycles_o,
  output logic signed [39:0]        fe_o,
  output logic signed [39:0]        b0_o,
  output logic signed [39:0]        a1_o,
  output logic signed [39:0]        a2_o,
  output logic signed [47:0]        pole_o,
  output logic signed [47:0]        gain_o,
  output logic signed [47:0]        gp_o,
  output logic signed [47:0]        gv_o,
  output logic signed [63:0]        gamma_o,
  output logic signed [63:0]        alpha_o,
  output logic signed [63:0]        beta_o,
  output logic                      clamped_o,
  output logic                      feasible_o,
  output logic                      math_error_o
);

  logic               e_start, e_recip, op_wait, done, bad;
  logic signed [63:0] e_a, e_b, e_bias, y;
  logic        [5:0]  e_f;
  logic       [127:0] p;

  // The stand-in: it keeps its request until its product is done, as the
  // meter keeps it to the end of a crossing's arithmetic.
  logic req, grant, own_start, own_busy_q;
  assign req = lend_i || own_busy_q;
  assign grant = req && !op_wait;
  assign own_start = grant && lend_i && !own_busy_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) own_busy_q <= 1'b0;
    else if (own_start) own_busy_q <= 1'b1;
    else if (own_busy_q && done) own_busy_q <= 1'b0;
  end
  assign held_o = grant;

  atmd_coefficient_engine u_engine (
    .clk_i, .rst_ni, .start_i, .fe_i, .corr_stiff_i, .corr_beta_i, .corr_we_i(1'b0), .cfg_i, .cfg_we_i,
    .cfg_word_i, .cfg_wdata_i, .cfg_swap_i,
    .hold_i(grant), .op_wait_o(op_wait), .corr_operand_o(), .unit_start_o(e_start), .unit_recip_o(e_recip),
    .unit_a_o(e_a), .unit_b_o(e_b), .unit_bias_o(e_bias), .unit_f_o(e_f), .unit_done_i(done),
    .unit_p_i(p), .unit_y_i(y), .unit_bad_i(bad), .busy_o, .cycles_o, .fe_o, .b0_o, .a1_o,
    .a2_o, .pole_o, .gain_o, .gp_o, .gv_o, .gamma_o, .alpha_o, .beta_o, .clamped_o,
    .feasible_o, .math_error_o
  );

  /* verilator lint_off PINCONNECTEMPTY */
  atmd_wide_unit u_wide_unit (
    .clk_i, .rst_ni, .clear_i(start_i && !grant), .start_i(grant ? own_start : e_start),
    .recip_i(grant ? 1'b0 : e_recip), .a_i(grant ? -64'sd123456789 : e_a),
    .b_i(grant ? 64'sd987654321 : e_b), .bias_i(grant ? 64'sd0 : e_bias),
    .f_i(grant ? 6'd44 : e_f), .busy_o(), .done_o(done), .p_o(p), .y_o(y), .bad_o(bad)
  );
  /* verilator lint_on PINCONNECTEMPTY */

endmodule

`default_nettype wire
