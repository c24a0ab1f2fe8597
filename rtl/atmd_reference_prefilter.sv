// SPDX-License-Identifier: Apache-2.0
// Low-pass on the reference ahead of the period meter, bit-exact to
// hls/reference_prefilter.hpp: two one-pole stages, gain 2^-shift by an
// arithmetic shift (no multiplier). A strobe_i's update runs over four
// clocks, one carry chain each (a 41-bit difference, then a 42-bit
// saturating add, per stage); ref_o, registered, is the period's value
// from valid_o (one clock, four clocks after strobe_i) until the next.
//
//   x = ref_i <<< 16                                 Q1.39 (40 b)
//   strobe_i: d1_q = x - y1_q, s_q = min(shift_i, 12)  Q2.39 (41 b, exact)
//   +1: y1_q = sat40(y1_q + (d1_q >>> s_q))          Q1.39 (floor, saturated)
//   +2: d2_q = y1_q - y2_q
//   +3: y2_q = sat40(y2_q + (d2_q >>> s_q)), ref_o = y2_q[39:16]  Q1.23 (floor)
//   +4: valid_o
// shift 0 passes ref_i through bit for bit. ref_i and shift_i are taken at
// strobe_i only (s_q: a configuration applied at that edge acts from the
// next period, as the whole update at the strobe would); clear_i
// abandons an update in flight. Strobes at least four clocks apart.
`default_nettype none
`include "atmd_assert.svh"

module atmd_reference_prefilter (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,  // synchronous: as after reset
  input  logic               strobe_i,
  input  logic signed [23:0] ref_i,    // Q1.23
  input  logic        [3:0]  shift_i,  // 0..12 (larger counts as 12)
  output logic               valid_o,  // ref_o new (one clock)
  output logic signed [23:0] ref_o     // Q1.23
);

  logic signed [39:0] y1_q, y2_q, y1_d, y2_d;
  logic signed [40:0] d1_q, d2_q, d1, d2;
  logic        [3:0]  s_q;
  logic        [3:0]  stage_q;  // one-hot: the update's next step (clocks +1 .. +4)

  // sat40 of a 42-bit sum: the bits above the result must agree (no
  // comparator carry chain behind the adder's).
  function automatic logic signed [39:0] sat40(input logic signed [41:0] v);
    if (&v[41:39] || !(|v[41:39])) sat40 = v[39:0];
    else sat40 = {v[41], {39{!v[41]}}};
  endfunction

  always_comb begin
    d1 = {ref_i[23], ref_i, 16'd0} - {y1_q[39], y1_q};
    d2 = {y1_q[39], y1_q} - {y2_q[39], y2_q};
    y1_d = sat40({{2{y1_q[39]}}, y1_q} + {d1_q[40], d1_q >>> s_q});
    y2_d = sat40({{2{y2_q[39]}}, y2_q} + {d2_q[40], d2_q >>> s_q});
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      y1_q <= '0;
      y2_q <= '0;
      stage_q <= '0;
    end else if (clear_i) begin
      y1_q <= '0;
      y2_q <= '0;
      stage_q <= '0;
    end else begin
      stage_q <= {stage_q[2:0], strobe_i};
      if (stage_q[0]) y1_q <= y1_d;
      if (stage_q[2]) y2_q <= y2_d;
    end
  end

  // Datapath registers: no reset (stage_q says when they hold a value).
  always_ff @(posedge clk_i) begin
    if (strobe_i) begin
      d1_q <= d1;
      s_q <= shift_i > 4'd12 ? 4'd12 : shift_i;
    end
    if (stage_q[1]) d2_q <= d2;
  end

  assign valid_o = stage_q[3];
  assign ref_o = y2_q[39:16];

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // An update at a time: a strobe in flight would mix two periods' stages.
  `ATMD_ASSERT(PrefilterStrobeWhenIdle, (strobe_i && !clear_i) |-> !(|stage_q[2:0]), clk_i, rst_ni)

endmodule

`default_nettype wire
