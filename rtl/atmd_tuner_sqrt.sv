// SPDX-License-Identifier: Apache-2.0
// Square root of a Q20.44 value, rounded to nearest, bit-exact to
// hls/tuner.hpp's sqrt_fixed<slow_t>(): digit by digit on rad = raw 2^44
// (shift, compare, subtract: no multiplier), one result bit a clock.
//
//   start_i: x_i (Q20.44 raw) taken; x <= 0 gives 0
//   rad = x 2^44 < 2^107: its bit pairs 53..0 (the model's pairs 63..54 are
//   zero and leave rem = root = 0, so starting at 53 changes no bit)
//   54 x { rem = 4 rem + pair; trial = 4 root + 1;
//          rem >= trial ? (rem -= trial, root = 2 root + 1) : root = 2 root }
//   rem > root ? root + 1 : root                    (round to nearest)
//   rem < 2^56 (rem <= 2 root), root < 2^54: 58-bit and 55-bit registers
// done_o 56 clocks after start_i; y_o holds until the next start. It has no
// multiplier, so it runs beside the block's products.
`default_nettype none
`include "atmd_assert.svh"

module atmd_tuner_sqrt (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               start_i,
  input  logic signed [63:0] x_i,
  output logic               busy_o,
  output logic               done_o,
  output logic signed [63:0] y_o
);

  logic [5:0]   i_q;      // the pair being taken, 53 .. 0
  logic         run_q, fin_q, done_q, zero_q;
  logic [107:0] rad_q;    // shifted left two bits a clock: the pair at [107:106]
  logic [57:0]  rem_q;
  logic [54:0]  root_q;
  logic [63:0]  y_q;

  logic [57:0] rem_sh, trial;
  logic        take;
  assign rem_sh = {rem_q[55:0], rad_q[107:106]};
  assign trial = {1'b0, root_q, 2'b01};
  assign take = rem_sh >= trial;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      run_q <= 1'b0;
      fin_q <= 1'b0;
      done_q <= 1'b0;
      i_q <= '0;
    end else if (start_i) begin
      run_q <= 1'b1;
      fin_q <= 1'b0;
      done_q <= 1'b0;
      i_q <= 6'd53;
    end else begin
      done_q <= fin_q;
      fin_q <= 1'b0;
      if (run_q) begin
        i_q <= i_q - 6'd1;
        if (i_q == 6'd0) begin
          run_q <= 1'b0;
          fin_q <= 1'b1;
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (start_i) begin
      rad_q <= {1'b0, x_i[62:0], 44'd0};
      zero_q <= x_i[63] || x_i == 64'sd0;
      rem_q <= '0;
      root_q <= '0;
    end else if (run_q) begin
      rad_q <= {rad_q[105:0], 2'b00};
      rem_q <= take ? rem_sh - trial : rem_sh;
      root_q <= {root_q[53:0], take};
    end
    if (fin_q) y_q <= zero_q ? 64'd0 : 64'(root_q) + 64'(rem_q > 58'(root_q));
  end

  assign busy_o = run_q || fin_q;
  assign done_o = done_q;
  assign y_o = y_q;

  // The root stays within its register: the top bit is never taken out.
  `ATMD_ASSERT(SqrtRootFits, run_q |-> !root_q[54], clk_i, rst_ni)

endmodule

`default_nettype wire
