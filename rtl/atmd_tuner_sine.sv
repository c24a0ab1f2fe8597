// SPDX-License-Identifier: Apache-2.0
// The tuner's sine/cosine source, bit-exact to hls/tuner.hpp's
// sincos_turns(): a quarter-wave table of 513 entries (514 words: the last
// repeats 512) in ROM, read one word a clock, and linear interpolation on a
// small multiplier of its own (16 x 21 bits, one DSP).
//
//   phase_i: p, 2^-32 turns (the phase accumulator's top 32 bits)
//   q = p[31:30], r = p[29:0]                      quadrant, offset
//   u_s = q odd ? 2^30 - r : r                     sin's argument, [0, 2^30]
//   u_c = q odd ? r : 2^30 - r                     cos's (sin at p + 1/4)
//   idx = u[30:21] (0..512), frac = u[20:0]        21-bit fraction
//   y0 = rom[idx], y1 = rom[idx + 1]               UQ1.23 (24 b, 2^23 = 1.0)
//   dy = y1 - y0                                   >= 0, < 2^15
//   y  = y0 + ((dy frac + 2^20) >> 21)             16 x 21 -> 36 b, half up
//   s_o = q >= 2 ? -y_s : y_s                      Q2.23 (25 b, ref_t)
//   c_o = q == 1 or 2 ? -y_c : y_c
// start_i to done_o: 8 clocks (4 ROM reads, 2 products, 2 sums); the
// outputs hold until the next start.
`default_nettype none
`include "atmd_assert.svh"

module atmd_tuner_sine (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               start_i,
  input  logic        [31:0] phase_i,
  output logic               done_o,
  output logic signed [24:0] s_o,   // Q2.23
  output logic signed [24:0] c_o    // Q2.23
);

  logic [23:0] rom [514];
`include "atmd_tuner_sine_rom.svh"

  logic [3:0]  step_q;    // 0 idle, 1..8 the sequence below
  logic [1:0]  quad_q;
  logic [30:0] us_q, uc_q;
  logic [9:0]  raddr;
  logic [23:0] rdata_q;
  logic [23:0] y0s_q, y0c_q, ys_q, yc_q;
  logic [15:0] dys_q, dyc_q;
  logic [36:0] prod_q;    // dy frac < 2^36

  // The two arguments (2^30 - r needs the 31st bit: r = 0 gives 2^30).
  logic [30:0] r31, us, uc;
  assign r31 = {1'b0, phase_i[29:0]};
  assign us = phase_i[30] ? (31'd1 << 30) - r31 : r31;
  assign uc = phase_i[30] ? r31 : (31'd1 << 30) - r31;

  // ROM read address by step: y0 and y1 of sin, then of cos.
  always_comb begin
    case (step_q)
      4'd1: raddr = us_q[30:21];
      4'd2: raddr = us_q[30:21] + 10'd1;
      4'd3: raddr = uc_q[30:21];
      default: raddr = uc_q[30:21] + 10'd1;
    endcase
  end

  always_ff @(posedge clk_i) rdata_q <= rom[raddr];

  // The one multiplier (sin's interval at step 4, cos's at 6) and the sum
  // y0 + rounded product (the product's top bits: 15 at most).
  logic [15:0] mul_a;
  logic [20:0] mul_b;
  logic [15:0] prod_r;   // < 2^15 + 1
  logic [23:0] y0_sel;
  assign mul_a = (step_q == 4'd4) ? dys_q : dyc_q;
  assign mul_b = (step_q == 4'd4) ? us_q[20:0] : uc_q[20:0];
  assign prod_r = 16'((prod_q + 37'd1048576) >> 21);
  assign y0_sel = (step_q == 4'd5) ? y0s_q : y0c_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      step_q <= '0;
    end else if (start_i) begin
      step_q <= 4'd1;
    end else if (step_q != 4'd0) begin
      step_q <= (step_q == 4'd8) ? 4'd0 : step_q + 4'd1;
    end
  end

  // Datapath: no reset (step_q says when a register holds a value).
  //   1: read y0_s   2: y0_s in, read y1_s   3: dy_s, read y0_c
  //   4: prod_s, y0_c in, read y1_c   5: y_s, dy_c   6: prod_c   7: y_c
  always_ff @(posedge clk_i) begin
    if (start_i) begin
      quad_q <= phase_i[31:30];
      us_q <= us;
      uc_q <= uc;
    end
    case (step_q)
      4'd2: y0s_q <= rdata_q;
      4'd3: dys_q <= 16'(rdata_q - y0s_q);
      4'd4: begin
        y0c_q <= rdata_q;
        prod_q <= 37'(mul_a * mul_b);
      end
      4'd5: begin
        dyc_q <= 16'(rdata_q - y0c_q);
        ys_q <= y0_sel + 24'(prod_r);
      end
      4'd6: prod_q <= 37'(mul_a * mul_b);
      4'd7: yc_q <= y0_sel + 24'(prod_r);
      default: ;
    endcase
  end

  assign done_o = step_q == 4'd8;
  assign s_o = quad_q[1] ? -$signed({1'b0, ys_q}) : $signed({1'b0, ys_q});
  assign c_o = (quad_q == 2'd1 || quad_q == 2'd2) ? -$signed({1'b0, yc_q}) :
                                                   $signed({1'b0, yc_q});

  // The ROM's interpolation neighbour exists: idx <= 512 (u <= 2^30).
  `ATMD_ASSERT(SineArgInRange, step_q == 4'd2 |-> us_q <= (31'd1 << 30) && uc_q <= (31'd1 << 30),
               clk_i, rst_ni)

endmodule

`default_nettype wire
