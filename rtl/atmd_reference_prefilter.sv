// SPDX-License-Identifier: Apache-2.0
// Low-pass on the reference ahead of the period meter, bit-exact to
// hls/reference_prefilter.hpp: two one-pole stages, gain 2^-shift by an
// arithmetic shift (no multiplier). State advances on strobe_i; ref_o is
// this period's value (combinational, as the meter takes it).
//
//   x = ref_i <<< 16                               Q1.39 (40 b)
//   d1 = x - y1_q                                  Q2.39 (41 b, exact)
//   y1_d = sat40(y1_q + (d1 >>> s))                Q1.39 (floor, saturated)
//   d2 = y1_d - y2_q, y2_d = sat40(y2_q + (d2 >>> s))
//   ref_o = y2_d[39:16]                            Q1.23 (floor)
// s = min(shift_i, 12); shift 0 passes ref_i through bit for bit.
`default_nettype none

module atmd_reference_prefilter (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,  // synchronous: as after reset
  input  logic               strobe_i,
  input  logic signed [23:0] ref_i,    // Q1.23
  input  logic        [3:0]  shift_i,  // 0..12 (larger counts as 12)
  output logic signed [23:0] ref_o     // Q1.23
);

  localparam logic signed [41:0] Max = 42'sh7f_ffff_ffff;  // sat40 bounds, 42 b wide
  localparam logic signed [41:0] Min = -42'sh80_0000_0000;

  logic signed [39:0] y1_q, y2_q, y1_d, y2_d;
  logic signed [40:0] d1, d2;
  logic signed [41:0] s1, s2;
  logic        [3:0]  sh;

  // No `return` in functions: Yosys 0.23 does not take it.
  function automatic logic signed [39:0] sat40(input logic signed [41:0] v);
    if (v > Max) sat40 = Max[39:0];
    else if (v < Min) sat40 = Min[39:0];
    else sat40 = v[39:0];
  endfunction

  always_comb begin
    sh = shift_i > 4'd12 ? 4'd12 : shift_i;
    d1 = {ref_i[23], ref_i, 16'd0} - {y1_q[39], y1_q};
    s1 = {{2{y1_q[39]}}, y1_q} + {d1[40], d1 >>> sh};
    y1_d = sat40(s1);
    d2 = {y1_d[39], y1_d} - {y2_q[39], y2_q};
    s2 = {{2{y2_q[39]}}, y2_q} + {d2[40], d2 >>> sh};
    y2_d = sat40(s2);
    ref_o = y2_d[39:16];
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      y1_q <= '0;
      y2_q <= '0;
    end else if (clear_i) begin
      y1_q <= '0;
      y2_q <= '0;
    end else if (strobe_i) begin
      y1_q <= y1_d;
      y2_q <= y2_d;
    end
  end

endmodule

`default_nettype wire
