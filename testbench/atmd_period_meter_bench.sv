// SPDX-License-Identifier: Apache-2.0
// The period meter with the shared unit to itself, as atmd_core gives it
// when the engine is idle: the top of the meter's Verilator bench
// (rtl_period_meter_test), with the meter's own ports. As in the core, the
// sample's step (ref_valid_i) comes four clocks after strobe_i (the
// prefilter's stages), ref_i held until then.
`default_nettype none

module atmd_period_meter_bench (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,
  input  logic               strobe_i,
  input  logic signed [23:0] ref_i,
  input  logic signed [23:0] hysteresis_i,
  input  logic        [3:0]  average_i,
  input  logic        [31:0] timeout_i,
  input  logic signed [47:0] period_min_i,
  input  logic signed [47:0] period_max_i,
  input  logic signed [63:0] fs_i,
  output logic               busy_o,
  output logic signed [39:0] fe_o,
  output logic signed [47:0] period_o,
  output logic               valid_o,
  output logic               ref_lost_o,
  output logic               updated_o,
  output logic               math_error_o
);

  logic               req, start, recip, done, bad;
  logic signed [63:0] a, b, bias, y;
  logic        [5:0]  f;
  logic       [127:0] p;

  logic [3:0] step_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) step_q <= '0;
    else if (clear_i) step_q <= '0;
    else step_q <= {step_q[2:0], strobe_i};
  end

  atmd_period_meter u_period_meter (
    .clk_i, .rst_ni, .clear_i, .strobe_i, .ref_i, .ref_valid_i(step_q[3]), .hysteresis_i, .average_i, .timeout_i,
    .period_min_i, .period_max_i, .fs_i, .busy_o, .fe_o, .period_o, .valid_o, .ref_lost_o,
    .updated_o, .math_error_o,
    .unit_req_o(req), .unit_grant_i(req), .unit_start_o(start), .unit_recip_o(recip),
    .unit_a_o(a), .unit_b_o(b), .unit_bias_o(bias), .unit_f_o(f), .unit_done_i(done),
    .unit_p_i(p), .unit_y_i(y), .unit_bad_i(bad)
  );

  /* verilator lint_off PINCONNECTEMPTY */
  atmd_wide_unit u_wide_unit (
    .clk_i, .rst_ni, .clear_i, .start_i(start), .recip_i(recip), .a_i(a), .b_i(b), .bias_i(bias),
    .f_i(f), .busy_o(), .done_o(done), .p_o(p), .y_o(y), .bad_o(bad)
  );
  /* verilator lint_on PINCONNECTEMPTY */

endmodule

`default_nettype wire
