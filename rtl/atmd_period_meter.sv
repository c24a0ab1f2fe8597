// SPDX-License-Identifier: Apache-2.0
// Period measurement of the excitation reference, bit-exact to
// hls/period_meter.hpp. A sample's step (strobe_i) is a few compares; a
// crossing's arithmetic then runs over the following clocks on one
// atmd_reciprocal and one atmd_wide_mul (which the reciprocal borrows for its
// Newton products), and its results (the outputs) are
// in place well before the next strobe: the core acts on them one period
// late, as the HLS core does (period_meter_estimate before period_meter).
//
//   strobe_i: ref_i (Q1.23) --hysteresis arm--> rising crossing prev < 0 <= ref
//   on a crossing, over about Clocks (~125) clocks:
//     d = ref - prev (Q26.38) -> reciprocal -> inv
//     offset = sat48(round(-ref * inv, 32 b))            Q16.32 in (-1, 0]
//     period = since + offset - offset_last              Q16.32 samples
//     ring of the last N periods (N = 1..8), sum (Q20.32, exact)
//     mean = sat48(round(sum * round(2^44 / N), 32 b))   Q16.32
//     fe = sat40(round(fs * reciprocal(mean), 32 b))     Q8.32 Hz
// Strobes must be further apart than a crossing's arithmetic (busy_o); the
// core's fast path takes longer, so it never meets one in flight.
`default_nettype none
`include "atmd_assert.svh"

module atmd_period_meter (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,         // synchronous: as after reset
  input  logic               strobe_i,
  input  logic signed [23:0] ref_i,           // Q1.23
  input  logic signed [23:0] hysteresis_i,    // Q1.23, >= 0
  input  logic        [3:0]  average_i,       // 1..8
  input  logic        [31:0] timeout_i,       // samples
  input  logic signed [47:0] period_min_i,    // Q16.32
  input  logic signed [47:0] period_max_i,    // Q16.32
  input  logic signed [63:0] fs_i,            // Q20.44 Hz
  output logic               busy_o,          // a crossing's arithmetic in flight
  output logic signed [39:0] fe_o,            // Q8.32 Hz
  output logic signed [47:0] period_o,        // Q16.32
  output logic               valid_o,
  output logic               ref_lost_o,
  output logic               updated_o,       // a new estimate since the last strobe
  output logic               math_error_o
);

  localparam logic [3:0] Idle = 4'd0, RecipD = 4'd1, WaitD = 4'd2, MulOffset = 4'd3,
                         WaitOffset = 4'd4, Period = 4'd5, Sum = 4'd6, MulMean = 4'd7,
                         WaitMean = 4'd8, RecipP = 4'd9, WaitP = 4'd10, MulFe = 4'd11,
                         WaitFe = 4'd12;

  // Sample state
  logic               armed_q, have_prev_q, have_cross_q;
  logic signed [23:0] prev_q;
  logic        [31:0] since_q;
  // Estimate state (written by the crossing's arithmetic)
  logic signed [47:0] offset_last_q;
  logic signed [47:0] periods_q [8];
  logic        [2:0]  head_q;
  logic        [3:0]  good_q;
  logic signed [39:0] fe_q;
  logic signed [47:0] period_avg_q;
  logic               valid_q, ref_lost_q, math_error_q, updated_q;
  // The crossing in flight
  logic        [3:0]  state_q;
  logic signed [23:0] r_q;            // ref at the crossing (>= 0)
  logic signed [63:0] d_q;            // ref - prev, Q26.38 (> 0)
  logic        [15:0] since_x_q;      // samples since the last crossing
  logic               count_q;        // the period counts (no timeout in between)
  logic        [3:0]  n_q;            // averaging length at the crossing
  logic               bad_q;          // the crossing's reciprocal saturated
  logic signed [47:0] offset_q;
  logic signed [51:0] sum_q;
  logic               neg_q;          // sign of the product in flight
  // The configuration the crossing's arithmetic uses, as at its strobe (a
  // COMMIT applied at that strobe must not reach the arithmetic after it)
  logic signed [47:0] period_min_q, period_max_q;
  logic signed [63:0] fs_q;

  // ---------------------------------------------------------------------------
  // The shared reciprocal and product
  // ---------------------------------------------------------------------------
  logic               rec_start, rec_done, rec_bad;
  logic signed [63:0] rec_x, rec_y;
  logic        [5:0]  rec_f;
  // The reciprocal's Newton products run on the meter's multiplier: the
  // crossing's steps are sequential, so the two never want it at once.
  logic         rec_mul_start, rec_active;
  logic [63:0]  rec_mul_a, rec_mul_b;
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_reciprocal u_reciprocal (
    .clk_i, .rst_ni, .clear_i, .start_i(rec_start), .x_i(rec_x), .f_i(rec_f), .busy_o(rec_active),
    .done_o(rec_done), .y_o(rec_y), .bad_o(rec_bad),
    .mul_start_o(rec_mul_start), .mul_a_o(rec_mul_a), .mul_b_o(rec_mul_b),
    .mul_done_i(mul_done), .mul_p_i(mul_p)
  );
  /* verilator lint_on PINCONNECTEMPTY */
  assign rec_start = state_q == RecipD || state_q == RecipP;
  // The mean Q16.32 -> Q20.44, exact
  assign rec_x = (state_q == RecipD) ? d_q : {{4{period_avg_q[47]}}, period_avg_q, 12'd0};
  assign rec_f = (state_q == RecipD) ? 6'd38 : 6'd44;

  logic         mul_start, mul_done;
  logic [63:0]  mul_a, mul_b, own_a, own_b;
  logic [127:0] mul_p;
  logic [3:0]   n_avg;
  logic [63:0]  inv_n;
  assign mul_a = rec_active ? rec_mul_a : own_a;
  assign mul_b = rec_active ? rec_mul_b : own_b;
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_wide_mul #(.W(64)) u_mul (
    .clk_i, .rst_ni, .clear_i, .start_i(mul_start || rec_mul_start), .a_i(mul_a), .b_i(mul_b),
    .bias_i('0), .busy_o(), .done_o(mul_done), .p_o(mul_p)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  // Signed products as magnitudes (exact; 2^63 fits 64 unsigned bits).
  function automatic logic [63:0] mag64(input logic signed [63:0] x);
    mag64 = x[63] ? -x : x;
  endfunction

  logic signed [63:0] sum_w;
  assign sum_w = {{12{sum_q[51]}}, sum_q};
  assign mul_start = state_q == MulOffset || state_q == MulMean || state_q == MulFe;
  always_comb begin
    case (state_q)
      MulOffset: begin  // ref >= 0 at a crossing, inv > 0 (max when saturated)
        own_a = rec_y;
        own_b = {{40{1'b0}}, r_q};
      end
      MulMean: begin
        own_a = mag64(sum_w);
        own_b = inv_n;
      end
      default: begin  // MulFe: inv_p >= 0
        own_a = mag64(fs_q);
        own_b = rec_y;
      end
    endcase
  end

  // ---------------------------------------------------------------------------
  // Roundings of the exact products
  // ---------------------------------------------------------------------------
  // Each at the width its product can reach (p = mul_p, the magnitude; s
  // its sign): floor(s p / 2^k) is p >> k, or -(p >> k) less one when a bit
  // below k is set, and rounding half up at bit d is
  // (floor(s p / 2^(d-1)) + 1) >>> 1. No 129-bit negation, adder or
  // comparator; the same bits as rounding the signed product.
  //   offset: -p, p = inv ref < 2^86 (inv < 2^63, 0 <= ref < 2^23)
  //   mean:   s = sign(sum), p = |sum| round(2^44 / N) < 2^96
  //   fe:     s = sign(fs), p = |fs| inv < 2^126
  /* verilator lint_off UNUSEDSIGNAL */
  logic signed [60:0] off_f, off_t;   // floor(-p / 2^28), plus one
  logic signed [54:0] mean_f, mean_t; // floor(s p / 2^43)
  logic signed [73:0] fe_f, fe_t;     // floor(s p / 2^55)
  /* verilator lint_on UNUSEDSIGNAL */
  logic signed [59:0]  offset_r;
  logic signed [53:0]  mean_r;
  logic signed [72:0]  fe_r;
  logic signed [47:0]  offset, mean;
  logic signed [39:0]  fe;
  logic signed [49:0]  period_exact;
  logic signed [47:0]  period;
  logic signed [51:0]  sum;
  always_comb begin
    off_f = -$signed({1'b0, mul_p[87:28]}) - 61'(|mul_p[27:0]);
    off_t = off_f + 61'sd1;
    offset_r = off_t[60:1];
    if (&offset_r[59:47] || !(|offset_r[59:47])) offset = offset_r[47:0];
    else offset = {offset_r[59], {47{!offset_r[59]}}};
    mean_f = neg_q ? -$signed({1'b0, mul_p[96:43]}) - 55'(|mul_p[42:0])
                   : $signed({1'b0, mul_p[96:43]});
    mean_t = mean_f + 55'sd1;
    mean_r = mean_t[54:1];
    if (&mean_r[53:47] || !(|mean_r[53:47])) mean = mean_r[47:0];
    else mean = {mean_r[53], {47{!mean_r[53]}}};
    fe_f = neg_q ? -$signed({1'b0, mul_p[127:55]}) - 74'(|mul_p[54:0])
                 : $signed({1'b0, mul_p[127:55]});
    fe_t = fe_f + 74'sd1;
    fe_r = fe_t[73:1];
    if (&fe_r[72:39] || !(|fe_r[72:39])) fe = fe_r[39:0];
    else fe = {fe_r[72], {39{!fe_r[72]}}};
    period_exact = {2'b00, since_x_q, 32'd0} + {{2{offset_q[47]}}, offset_q} -
                   {{2{offset_last_q[47]}}, offset_last_q};
    if (period_exact > ((50'sd1 <<< 47) - 50'sd1)) period = 48'sh7fff_ffff_ffff;
    else if (period_exact < -(50'sd1 <<< 47)) period = -48'sh7fff_ffff_ffff - 48'sd1;
    else period = period_exact[47:0];
    sum = '0;
    for (int k = 0; k < 8; k++) begin
      if (4'(k) < n_q) sum = sum + {{4{periods_q[k][47]}}, periods_q[k]};
    end
  end

  always_comb begin
    n_avg = (average_i < 4'd1) ? 4'd1 : (average_i > 4'd8) ? 4'd8 : average_i;
    // round(2^44 / N), the HLS model's ratio table
    case (n_q)
      4'd1: inv_n = 64'd17592186044416;
      4'd2: inv_n = 64'd8796093022208;
      4'd3: inv_n = 64'd5864062014805;
      4'd4: inv_n = 64'd4398046511104;
      4'd5: inv_n = 64'd3518437208883;
      4'd6: inv_n = 64'd2932031007403;
      4'd7: inv_n = 64'd2513169434917;
      default: inv_n = 64'd2199023255552;
    endcase
  end

  // ---------------------------------------------------------------------------
  // The sample's step
  // ---------------------------------------------------------------------------
  logic        armed_d, crossing;
  logic [31:0] since_d;
  always_comb begin
    since_d = since_q;
    if (have_cross_q && since_q < timeout_i) since_d = since_q + 32'd1;
    armed_d = armed_q || (ref_i < -hysteresis_i);
    crossing = armed_d && have_prev_q && prev_q < 0 && ref_i >= 0;
  end

  // The period's place in the ring and the count of good periods after it
  logic       in_range;
  logic [3:0] good_next;
  assign in_range = period >= period_min_q && period <= period_max_q;
  assign good_next = !in_range ? 4'd0 : (good_q < n_q) ? good_q + 4'd1 : good_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      armed_q <= 1'b0;
      have_prev_q <= 1'b0;
      have_cross_q <= 1'b0;
      prev_q <= '0;
      since_q <= '0;
      offset_last_q <= '0;
      for (int k = 0; k < 8; k++) periods_q[k] <= '0;
      head_q <= '0;
      good_q <= '0;
      fe_q <= '0;
      period_avg_q <= '0;
      valid_q <= 1'b0;
      ref_lost_q <= 1'b1;
      math_error_q <= 1'b0;
      updated_q <= 1'b0;
      state_q <= Idle;
    end else if (clear_i) begin
      armed_q <= 1'b0;
      have_prev_q <= 1'b0;
      have_cross_q <= 1'b0;
      prev_q <= '0;
      since_q <= '0;
      offset_last_q <= '0;
      for (int k = 0; k < 8; k++) periods_q[k] <= '0;
      head_q <= '0;
      good_q <= '0;
      fe_q <= '0;
      period_avg_q <= '0;
      valid_q <= 1'b0;
      ref_lost_q <= 1'b1;
      math_error_q <= 1'b0;
      updated_q <= 1'b0;
      state_q <= Idle;
    end else if (strobe_i) begin
      updated_q <= 1'b0;
      prev_q <= ref_i;
      have_prev_q <= 1'b1;
      armed_q <= armed_d;
      since_q <= since_d;
      if (crossing) begin
        armed_q <= 1'b0;
        have_cross_q <= 1'b1;
        ref_lost_q <= 1'b0;
        since_q <= '0;
        state_q <= RecipD;
      end else if (have_cross_q && since_d >= timeout_i) begin
        have_cross_q <= 1'b0;
        good_q <= '0;
        valid_q <= 1'b0;
        ref_lost_q <= 1'b1;
      end
    end else begin
      case (state_q)
        WaitD: if (rec_done) state_q <= MulOffset;
        MulOffset: state_q <= WaitOffset;
        WaitOffset: if (mul_done) state_q <= Period;
        Period: begin
          offset_last_q <= offset_q;
          math_error_q <= math_error_q || bad_q;
          state_q <= Idle;
          if (count_q) begin
            if (in_range) begin
              for (int k = 0; k < 8; k++) begin
                if (3'(k) == head_q) periods_q[k] <= period;
              end
              head_q <= ({1'b0, head_q} + 4'd1 >= n_q) ? 3'd0 : head_q + 3'd1;
            end
            good_q <= good_next;
            if (good_next == n_q) state_q <= Sum;
          end
        end
        Sum: state_q <= MulMean;
        MulMean: state_q <= WaitMean;
        WaitMean: if (mul_done) state_q <= RecipP;
        RecipP: state_q <= WaitP;
        WaitP: if (rec_done) state_q <= MulFe;
        MulFe: state_q <= WaitFe;
        WaitFe: begin
          if (mul_done) begin
            fe_q <= fe;
            valid_q <= 1'b1;
            updated_q <= 1'b1;
            math_error_q <= math_error_q || rec_bad;
            state_q <= Idle;
          end
        end
        RecipD: state_q <= WaitD;
        default: state_q <= Idle;
      endcase
      if (state_q == WaitMean && mul_done) period_avg_q <= mean;
    end
  end

  // Datapath registers of the crossing in flight: no reset (state_q says
  // when they hold a value).
  always_ff @(posedge clk_i) begin
    if (strobe_i && crossing) begin
      r_q <= ref_i;
      d_q <= {{25{ref_i[23]}}, ref_i, 15'd0} - {{25{prev_q[23]}}, prev_q, 15'd0};
      since_x_q <= since_d[15:0];
      count_q <= have_cross_q && since_d < timeout_i;
      n_q <= n_avg;
      period_min_q <= period_min_i;
      period_max_q <= period_max_i;
      fs_q <= fs_i;
    end
    if (state_q == WaitD && rec_done) bad_q <= rec_bad;
    if (state_q == WaitOffset && mul_done) offset_q <= offset;
    if (state_q == Sum) sum_q <= sum;
    if (state_q == MulOffset) neg_q <= 1'b0;
    if (state_q == MulMean) neg_q <= sum_q[51];
    if (state_q == MulFe) neg_q <= fs_q[63];
  end

  assign busy_o = state_q != Idle;
  assign fe_o = fe_q;
  assign period_o = period_avg_q;
  assign valid_o = valid_q;
  assign ref_lost_o = ref_lost_q;
  assign updated_o = updated_q;
  assign math_error_o = math_error_q;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // The documented contract: strobes further apart than a crossing's
  // arithmetic. A strobe in flight would freeze it, or restart it on a crossing.
  `ATMD_ASSERT(MeterStrobeWhenIdle, (strobe_i && !clear_i) |-> !busy_o, clk_i, rst_ni)
  // The state register holds one of the thirteen states.
  `ATMD_ASSERT(MeterStateLegal, state_q <= WaitFe, clk_i, rst_ni)
  // The shared product is issued only on an idle multiplier (a restart would
  // drop the product in flight, and the wide multiplier allows one), by one
  // user at a time (the meter's own steps or the reciprocal's).
  `ATMD_ASSERT(MeterMulIssueIdle, (mul_start || rec_mul_start) |-> !u_mul.busy_o, clk_i, rst_ni)
  `ATMD_ASSERT(MeterMulOneUser, !(mul_start && rec_mul_start), clk_i, rst_ni)
  // The crossing's averaging length is the clamped 1..8 (the ring and 2^44 / N table).
  `ATMD_ASSERT(MeterAverageInRange, (state_q != Idle) |-> (n_q >= 4'd1 && n_q <= 4'd8),
               clk_i, rst_ni)
  // An estimate is never valid while the reference is reported lost.
  `ATMD_ASSERT(MeterValidNotLost, valid_o |-> !ref_lost_o, clk_i, rst_ni)

endmodule

`default_nettype wire
