// SPDX-License-Identifier: Apache-2.0
// Fixed-point reciprocal over clocks, bit-exact to hls/reciprocal.hpp: the
// Newton steps' six products on its parent's atmd_wide_mul (64 x 16 per
// clock; the mul_* port), so the reciprocal has no multiplier of its own and
// shares the one its parent (period meter, coefficient engine) uses between
// reciprocals. Every operand is below 2^63 and every product below 2^125, so
// a signed and an unsigned multiplier give the same bits.
//
//   start_i: x_i (64 b, f_i fraction bits) taken
//   x > 0 = m 2^e, m in [1, 2) rounded to Q1.39      LZC, NORM (2 clocks)
//   y0 = seed[m[38:33]]                              Q1.15 table (64 entries)
//   3 x { e = round_half_up(2 - m y, Q3.60)           product 1 (6 clocks)
//         y = round_half_up(y e, Q2.60) }             product 2 (6 clocks)
//   r = round_half_up(y, Q1.40); sh = 2 f - k - 40   FIN1
//   1/x = r 2^sh, rounded half up; saturated to max  FIN2, bad_o set
//   done_o 47 clocks after start_i, for every x (a fixed latency: the
//   engine's clock count is modelled in HLS), y_o, bad_o held
// x <= 0 gives the largest value and bad_o.
`default_nettype none
`include "atmd_assert.svh"

module atmd_reciprocal (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,   // synchronous: abandon a reciprocal
  input  logic               start_i,
  input  logic signed [63:0] x_i,
  input  logic        [5:0]  f_i,       // fraction bits of x_i and y_o, 1..63
  output logic               busy_o,
  output logic               done_o,    // one clock; y_o, bad_o valid from here
  output logic signed [63:0] y_o,
  output logic               bad_o,
  // The parent's multiplier (atmd_wide_mul, bias 0): a product started by
  // mul_start_o with mul_a_o, mul_b_o; mul_p_i valid at mul_done_i. The
  // parent routes it here while this unit is busy.
  output logic               mul_start_o,
  output logic        [63:0] mul_a_o,
  output logic        [63:0] mul_b_o,
  input  logic               mul_done_i,
  input  logic       [127:0] mul_p_i
);

  localparam logic [63:0] Max = {1'b0, {63{1'b1}}};

  // Seeds round(2^15 * 128 / (129 + 2 i)), the HLS model's table (generated
  // from the same formula; Yosys 0.23 reads neither constant functions with
  // return nor literal-width casts, hence the case table).
  function automatic logic [15:0] seed(input logic [5:0] i);
    case (i)
      6'd0: seed = 16'd32514;
      6'd1: seed = 16'd32018;
      6'd2: seed = 16'd31536;
      6'd3: seed = 16'd31069;
      6'd4: seed = 16'd30615;
      6'd5: seed = 16'd30175;
      6'd6: seed = 16'd29747;
      6'd7: seed = 16'd29331;
      6'd8: seed = 16'd28926;
      6'd9: seed = 16'd28533;
      6'd10: seed = 16'd28150;
      6'd11: seed = 16'd27777;
      6'd12: seed = 16'd27414;
      6'd13: seed = 16'd27060;
      6'd14: seed = 16'd26715;
      6'd15: seed = 16'd26379;
      6'd16: seed = 16'd26052;
      6'd17: seed = 16'd25732;
      6'd18: seed = 16'd25420;
      6'd19: seed = 16'd25116;
      6'd20: seed = 16'd24818;
      6'd21: seed = 16'd24528;
      6'd22: seed = 16'd24245;
      6'd23: seed = 16'd23967;
      6'd24: seed = 16'd23697;
      6'd25: seed = 16'd23432;
      6'd26: seed = 16'd23173;
      6'd27: seed = 16'd22920;
      6'd28: seed = 16'd22672;
      6'd29: seed = 16'd22429;
      6'd30: seed = 16'd22192;
      6'd31: seed = 16'd21960;
      6'd32: seed = 16'd21732;
      6'd33: seed = 16'd21509;
      6'd34: seed = 16'd21291;
      6'd35: seed = 16'd21077;
      6'd36: seed = 16'd20867;
      6'd37: seed = 16'd20662;
      6'd38: seed = 16'd20460;
      6'd39: seed = 16'd20262;
      6'd40: seed = 16'd20068;
      6'd41: seed = 16'd19878;
      6'd42: seed = 16'd19692;
      6'd43: seed = 16'd19508;
      6'd44: seed = 16'd19329;
      6'd45: seed = 16'd19152;
      6'd46: seed = 16'd18979;
      6'd47: seed = 16'd18809;
      6'd48: seed = 16'd18641;
      6'd49: seed = 16'd18477;
      6'd50: seed = 16'd18316;
      6'd51: seed = 16'd18157;
      6'd52: seed = 16'd18001;
      6'd53: seed = 16'd17848;
      6'd54: seed = 16'd17697;
      6'd55: seed = 16'd17549;
      6'd56: seed = 16'd17404;
      6'd57: seed = 16'd17261;
      6'd58: seed = 16'd17120;
      6'd59: seed = 16'd16981;
      6'd60: seed = 16'd16845;
      6'd61: seed = 16'd16710;
      6'd62: seed = 16'd16578;
      6'd63: seed = 16'd16448;
      default: seed = 16'd0;
    endcase
  endfunction

  localparam logic [3:0] Idle = 4'd0, Lzc = 4'd1, Norm = 4'd2, IssueMy = 4'd3, WaitMy = 4'd4,
                         IssueYe = 4'd5, WaitYe = 4'd6, Fin1 = 4'd7, Fin2 = 4'd8, Done = 4'd9;

  logic [3:0]   state_q;
  logic [63:0]  x_q;
  logic [5:0]   f_q;
  logic [6:0]   k_q;
  logic [39:0]  m_q;       // Q1.39
  logic [61:0]  y_q;       // Q2.60
  logic [62:0]  e_q;       // Q3.60
  logic [1:0]   step_q;
  logic [40:0]  r_q;       // Q1.40
  logic signed [9:0] sh_q;
  logic signed [63:0] y_out_q;
  logic         bad_q, nonpos_q;

  // The shared product
  logic         mul_done;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [127:0] mul_p;  // below 2^125; each rounding takes the bits it needs
  /* verilator lint_on UNUSEDSIGNAL */
  assign mul_done = mul_done_i;
  assign mul_p = mul_p_i;
  assign mul_start_o = state_q == IssueMy || state_q == IssueYe;
  assign mul_a_o = (state_q == IssueMy) ? {24'd0, m_q} : {2'd0, y_q};
  assign mul_b_o = (state_q == IssueMy) ? {2'd0, y_q} : {1'd0, e_q};

  // Leading one (x_q > 0 here: bit 63 clear; 0 for x_q = 0), as and-or
  // trees: the highest of eight 8-bit groups with a one, and the highest one
  // in each group (a priority chain over 63 bits is 63 muxes deep).
  logic [62:0] xl;
  logic [6:0]  k;
  logic [7:0]  grp_any, grp_top;
  logic [23:0] grp_pos;  // group g's highest one at [3 g +: 3]
  logic        higher;
  assign xl = x_q[62:0];
  always_comb begin
    for (int g = 0; g < 8; g++) begin
      grp_any[g] = 1'b0;
      grp_pos[3 * g +: 3] = 3'd0;
      higher = 1'b0;
      for (int j = 7; j >= 0; j--) begin
        if (8 * g + j < 63) begin
          grp_pos[3 * g +: 3] = grp_pos[3 * g +: 3] | (3'(j) & {3{xl[8 * g + j] && !higher}});
          higher = higher || xl[8 * g + j];
        end
      end
      grp_any[g] = higher;
    end
    higher = 1'b0;
    k = '0;
    for (int g = 7; g >= 0; g--) begin
      grp_top[g] = grp_any[g] && !higher;
      higher = higher || grp_any[g];
      k = k | ({1'b0, 3'(g), grp_pos[3 * g +: 3]} & {7{grp_top[g]}});
    end
  end

  // Every rounding below is written at the width its result needs: round
  // half up of v at bit d is ((v >> (d - 1)) + 1) >> 1, so no adder or
  // shifter is wider than the bits it keeps (128-bit intermediates cost
  // thousands of LUTs and change no bit).

  // Mantissa to Q1.39, rounded half up when bits are dropped (k > 39: x
  // shifted right by k - 39); a carry to 2.0 renormalizes. Both directions
  // are one right shift of x 2^41 by k + 1 (1..63): t = x 2^(40 - k), the
  // mantissa with one more bit, exact for k <= 39 (t even there) and
  // floor(x / 2^(k - 40)) above; (t + (k > 39)) / 2 rounds it.
  /* verilator lint_off UNUSEDSIGNAL */
  logic [103:0] t_full;  // only the low 42 bits are the mantissa's (t < 2^41)
  /* verilator lint_on UNUSEDSIGNAL */
  logic [41:0]  t;
  logic [40:0]  m_r;
  logic [6:0]   k_adj;
  logic [39:0]  m;
  logic [5:0]   t_sh;
  assign t_sh = 6'(k_q + 7'd1);
  always_comb begin
    t_full = {x_q[62:0], 41'd0} >> t_sh;
    t = t_full[41:0];
    m_r = 41'((t + {41'd0, k_q > 7'd39}) >> 1);
    k_adj = k_q;
    m = m_r[39:0];
    if (m_r[40]) begin
      m = m_r[40:1];
      k_adj = k_q + 7'd1;
    end
  end

  // Newton step halves. e = 2 - m y rounded to Q3.60 (m y is Q3.99, below
  // 2^102): floor((2^100 - p) / 2^38) = 2^62 - ceil(p / 2^38) (mod 2^64),
  // then the half-up step. y e rounded to Q2.60: bits 59 up of p plus one.
  logic [63:0] e_q38;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [63:0] e_t;   // bit 0 is the rounding's, dropped
  logic [62:0] ye_t;
  /* verilator lint_on UNUSEDSIGNAL */
  /* verilator lint_off UNUSEDSIGNAL */
  logic [42:0] r_t;  // bit 42 is 0 (y < 2^61)
  /* verilator lint_on UNUSEDSIGNAL */
  always_comb begin
    e_q38 = (64'd1 << 62) - mul_p[101:38] - 64'(mul_p[37:0] != 38'd0);
    e_t = e_q38 + 64'd1;
    ye_t = mul_p[121:59] + 63'd1;
    r_t = y_q[61:19] + 43'd1;
  end

  // Denormalization: r 2^sh, rounded half up; sh >= 23 saturates (r >= 2^39
  // there, the value at or past 2^62 and treated as too large, as the HLS
  // routine's comparison of the whole shifted value); r << 22 and every
  // right shift fit 63 bits.
  logic [9:0]  rsh;  // -sh_q, the right shift when sh_q < 0
  logic [62:0] shifted;
  logic        too_big;
  logic [41:0] r_down, r_half;
  assign rsh = -sh_q;
  always_comb begin
    r_down = 42'({1'b0, r_q} >> (rsh[5:0] - 6'd1));
    r_half = (r_down + 42'd1) >> 1;
    too_big = !sh_q[9] && sh_q >= 10'sd23;
    if (!sh_q[9]) shifted = 63'({22'd0, r_q} << sh_q[4:0]);
    else if (rsh >= 10'd60) shifted = '0;
    else shifted = {21'd0, r_half};
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= Idle;
      y_out_q <= '0;
      bad_q <= 1'b0;
      step_q <= '0;
    end else if (clear_i) begin
      state_q <= Idle;
    end else if (start_i) begin
      state_q <= Lzc;
    end else begin
      case (state_q)
        Lzc: state_q <= Norm;
        Norm: begin
          step_q <= '0;
          state_q <= IssueMy;
        end
        IssueMy: state_q <= WaitMy;
        WaitMy: if (mul_done) state_q <= IssueYe;
        IssueYe: state_q <= WaitYe;
        WaitYe: begin
          if (mul_done) begin
            step_q <= step_q + 2'd1;
            state_q <= (step_q == 2'd2) ? Fin1 : IssueMy;
          end
        end
        Fin1: state_q <= Fin2;
        Fin2: begin
          if (nonpos_q || too_big) begin
            y_out_q <= Max;
            bad_q <= 1'b1;
          end else begin
            y_out_q <= {1'b0, shifted};
            bad_q <= 1'b0;
          end
          state_q <= Done;
        end
        default: state_q <= Idle;  // Done, Idle
      endcase
    end
  end

  // Datapath registers: no reset (the state says when they hold a value).
  always_ff @(posedge clk_i) begin
    if (start_i) begin
      x_q <= x_i;
      f_q <= f_i;
    end
    if (state_q == Lzc) begin
      k_q <= k;
      // From x_q, not x_i: no compare behind the caller's operand logic.
      nonpos_q <= x_q[63] || !(|x_q);  // the steps run on regardless (fixed latency)
    end
    if (state_q == Norm) begin
      m_q <= m;
      k_q <= k_adj;
      y_q <= {1'b0, seed(m[38:33]), 45'd0};
    end
    if (state_q == WaitMy && mul_done) e_q <= e_t[63:1];
    if (state_q == WaitYe && mul_done) y_q <= ye_t[62:1];
    if (state_q == Fin1) begin
      r_q <= r_t[41:1];  // y < 2^61: bit 42 is 0
      sh_q <= $signed({3'b000, f_q, 1'b0}) - $signed({3'b000, k_q}) - 10'sd40;
    end
  end

  assign busy_o = state_q != Idle && state_q != Done;
  assign done_o = state_q == Done;
  assign y_o = y_out_q;
  assign bad_o = bad_q;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // Every user waits for done_o (or clears) before a start: a start in flight
  // would silently abandon the reciprocal and break the fixed latency.
  `ATMD_ASSERT(RecipStartWhenIdle, (start_i && !clear_i) |-> !busy_o, clk_i, rst_ni)
  // done_o is one clock: Done always leaves for Idle (or Lzc on a new start).
  `ATMD_ASSERT(RecipDoneOneClock, done_o |=> !done_o, clk_i, rst_ni)
  // The state register holds one of the ten states.
  `ATMD_ASSERT(RecipStateLegal, state_q <= Done, clk_i, rst_ni)
  // (That each product is issued on an idle multiplier is asserted where the
  // multiplier is: the period meter and the coefficient engine.)

endmodule

`default_nettype wire
