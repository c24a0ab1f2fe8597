// SPDX-License-Identifier: Apache-2.0
// Period measurement of the excitation reference, bit-exact to
// hls/period_meter.hpp. A sample comes in two parts: strobe_i (the core's
// update) takes the configuration and the timeout's compares, ref_valid_i
// (the prefiltered reference, a few clocks later: atmd_reference_prefilter)
// the sample's step, a few compares on ref_i. A crossing's arithmetic then
// runs over the following clocks on the slow path's shared multiplier and
// reciprocal (atmd_wide_unit, the unit_* port: requested by unit_req_o,
// used once unit_grant_i), and its results (the outputs) are in place well
// before the next strobe: the core acts on them one period late, as the
// HLS core does (period_meter_estimate before period_meter).
//
//   strobe_i: -hysteresis, N, period bounds, fs as at the update; since + 1
//     and its timeout (32 b compares), updated_o cleared
//   ref_valid_i: ref_i (Q1.23) --hysteresis arm--> rising crossing
//     prev < 0 <= ref
//   on a crossing, over at most ~230 clocks (the unit's two loans of 55 and
//   62, the ring's sum, the waits for the engine's operations):
//     d = ref - prev (Q26.38) -> reciprocal -> inv
//     offset = sat48(round(inv * -ref, 32 b))            Q16.32 in (-1, 0]
//     period = sat48(since + offset - offset_last)       Q16.32 samples (50 b
//       sum, registered), then its range check (48 b compares) a clock later
//     ring of the last N periods (N = 1..8, RAM), sum (Q20.32, exact; one
//       entry per clock)
//     mean = sat48(round(sum * round(2^44 / N), 32 b))   Q16.32
//     fe = sat40(round(fs * reciprocal(mean), 32 b))     Q8.32 Hz
// Strobes must be further apart than a sample's step and a crossing's
// arithmetic (busy_o, from strobe_i on); the core's fast path takes longer,
// so it never meets one in flight.
`default_nettype none
`include "atmd_assert.svh"

module atmd_period_meter (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               clear_i,         // synchronous: as after reset
  input  logic               strobe_i,        // the update: configuration taken
  input  logic signed [23:0] ref_i,           // Q1.23, with ref_valid_i
  input  logic               ref_valid_i,     // the sample's step (after strobe_i)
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
  output logic               math_error_o,
  // The shared unit (atmd_wide_unit): requested from a crossing to the end
  // of its arithmetic, operations started only while granted.
  output logic               unit_req_o,
  input  logic               unit_grant_i,
  output logic               unit_start_o,
  output logic               unit_recip_o,
  output logic signed [63:0] unit_a_o,
  output logic signed [63:0] unit_b_o,
  output logic signed [63:0] unit_bias_o,
  output logic        [5:0]  unit_f_o,
  input  logic               unit_done_i,
  /* verilator lint_off UNUSEDSIGNAL */
  input  logic       [127:0] unit_p_i,  // bits below the lowest rounding (29) not needed
  /* verilator lint_on UNUSEDSIGNAL */
  input  logic signed [63:0] unit_y_i,
  input  logic               unit_bad_i
);

  localparam logic [3:0] Idle = 4'd0, RecipD = 4'd1, WaitD = 4'd2, MulOffset = 4'd3,
                         WaitOffset = 4'd4, Period = 4'd5, Sum = 4'd6, MulMean = 4'd7,
                         WaitMean = 4'd8, RecipP = 4'd9, WaitP = 4'd10, MulFe = 4'd11,
                         WaitFe = 4'd12, Range = 4'd13;

  // Sample state
  logic               pend_q;         // strobe_i taken, its step (ref_valid_i) to come
  logic               armed_q, have_prev_q, have_cross_q;
  logic signed [23:0] prev_q;
  logic        [31:0] since_q;
  // Estimate state (written by the crossing's arithmetic)
  logic signed [47:0] offset_last_q;
  logic        [7:0]  written_q;      // ring entries written since the clear (the rest read 0)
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
  logic signed [47:0] offset_q, period_q;
  logic signed [51:0] sum_q;
  logic        [3:0]  k_q;            // the sum's next entry
  // The configuration the step and a crossing's arithmetic use, as at
  // strobe_i (a COMMIT applied at that edge must not reach them), and the
  // step's timeout, from the sample state (unchanged until the step)
  logic signed [23:0] neg_hyst_q;     // -hysteresis (24 b, as the compare's width)
  logic signed [47:0] period_min_q, period_max_q;
  logic signed [63:0] fs_q;
  logic        [31:0] since_d_q;      // since + 1 unless timed out
  logic               tmo_q;          // since + 1 >= timeout: a crossing's period lost

  // ---------------------------------------------------------------------------
  // The crossing's operations on the shared unit
  // ---------------------------------------------------------------------------
  // Each product is signed and carries its rounding as a bias: 2^(d-1) makes
  // p >>> d the product rounded half up at bit d.
  //   offset: inv * -ref + 2^28, >>> 29   (inv < 2^63, 0 <= ref < 2^23)
  //   mean:   sum * round(2^44 / N) + 2^43, >>> 44   (|sum| < 2^51)
  //   fe:     fs * inv_p + 2^55, >>> 56   (|fs| < 2^63, inv_p < 2^63)
  logic       op_state, grant_start;
  logic [3:0] n_avg;
  logic [63:0] inv_n;
  assign op_state = state_q == RecipD || state_q == RecipP || state_q == MulOffset ||
                    state_q == MulMean || state_q == MulFe;
  assign grant_start = op_state && unit_grant_i;
  // Not while the ring is summed: the engine goes on meanwhile.
  assign unit_req_o = state_q != Idle && state_q != Period && state_q != Range &&
                      state_q != Sum;
  assign unit_start_o = grant_start;
  assign unit_recip_o = state_q == RecipD || state_q == RecipP;
  assign unit_f_o = (state_q == RecipD) ? 6'd38 : 6'd44;
  always_comb begin
    unique case (state_q)
      RecipD: begin
        unit_a_o = d_q;
        unit_b_o = '0;
        unit_bias_o = '0;
      end
      RecipP: begin  // the mean Q16.32 -> Q20.44, exact
        unit_a_o = {{4{period_avg_q[47]}}, period_avg_q, 12'd0};
        unit_b_o = '0;
        unit_bias_o = '0;
      end
      MulOffset: begin
        unit_a_o = unit_y_i;
        unit_b_o = -{{40{1'b0}}, r_q};
        unit_bias_o = 64'sd1 <<< 28;
      end
      MulMean: begin
        unit_a_o = {{12{sum_q[51]}}, sum_q};
        unit_b_o = inv_n;
        unit_bias_o = 64'sd1 <<< 43;
      end
      default: begin  // MulFe (and idle: no start)
        unit_a_o = fs_q;
        unit_b_o = unit_y_i;
        unit_bias_o = 64'sd1 <<< 55;
      end
    endcase
  end

  // ---------------------------------------------------------------------------
  // Roundings of the exact products, saturated: a check that the bits above
  // the result agree (no 128-bit comparator)
  // ---------------------------------------------------------------------------
  /* verilator lint_off UNUSEDSIGNAL */
  logic signed [98:0]  off_r;   // p >>> 29
  logic signed [83:0]  mean_r;  // p >>> 44
  logic signed [71:0]  fe_r;    // p >>> 56
  /* verilator lint_on UNUSEDSIGNAL */
  logic signed [47:0]  offset, mean;
  logic signed [39:0]  fe;
  logic signed [49:0]  period_exact;
  logic signed [47:0]  period;
  always_comb begin
    off_r = $signed(unit_p_i[127:29]);
    if (&off_r[98:47] || !(|off_r[98:47])) offset = off_r[47:0];
    else offset = {off_r[98], {47{!off_r[98]}}};
    mean_r = $signed(unit_p_i[127:44]);
    if (&mean_r[83:47] || !(|mean_r[83:47])) mean = mean_r[47:0];
    else mean = {mean_r[83], {47{!mean_r[83]}}};
    fe_r = $signed(unit_p_i[127:56]);
    if (&fe_r[71:39] || !(|fe_r[71:39])) fe = fe_r[39:0];
    else fe = {fe_r[71], {39{!fe_r[71]}}};
    period_exact = {2'b00, since_x_q, 32'd0} + {{2{offset_q[47]}}, offset_q} -
                   {{2{offset_last_q[47]}}, offset_last_q};
    if (&period_exact[49:47] || !(|period_exact[49:47])) period = period_exact[47:0];
    else period = {period_exact[49], {47{!period_exact[49]}}};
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
  // At strobe_i: since_d = since + 1 while counting (since < timeout) and
  // the timeout since_d >= timeout, as an equality once counting (since + 1
  // <= timeout there), not a compare behind the increment.
  logic        armed_d, crossing, since_lt;
  logic [31:0] since_inc, since_d;
  always_comb begin
    since_lt = since_q < timeout_i;
    since_inc = since_q + 32'd1;
    since_d = (have_cross_q && since_lt) ? since_inc : since_q;
    armed_d = armed_q || (ref_i < neg_hyst_q);
    crossing = armed_d && have_prev_q && prev_q < 0 && ref_i >= 0;
  end

  // The period's place in the ring and the count of good periods after it
  logic       in_range;
  logic [3:0] good_next;
  assign in_range = period_q >= period_min_q && period_q <= period_max_q;
  assign good_next = !in_range ? 4'd0 : (good_q < n_q) ? good_q + 4'd1 : good_q;

  // ---------------------------------------------------------------------------
  // The ring of periods, in RAM: written at a crossing's Period step, read
  // one entry per clock while summed (an entry not written since the clear
  // reads 0, as the cleared ring of the HLS model)
  // ---------------------------------------------------------------------------
  logic               ring_we, ring_written_q;
  logic signed [47:0] ring_rdata, entry;
  assign ring_we = state_q == Range && count_q && in_range;
  atmd_ram_1r1w #(.Words(8), .Width(48)) u_ring (
    .clk_i, .we_i(ring_we), .waddr_i(head_q), .wdata_i(period_q), .re_i(1'b1), .raddr_i(k_q[2:0]),
    .rdata_o(ring_rdata)
  );
  always_ff @(posedge clk_i) ring_written_q <= written_q[k_q[2:0]];
  assign entry = ring_written_q ? ring_rdata : 48'sd0;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pend_q <= 1'b0;
      armed_q <= 1'b0;
      have_prev_q <= 1'b0;
      have_cross_q <= 1'b0;
      prev_q <= '0;
      since_q <= '0;
      offset_last_q <= '0;
      written_q <= '0;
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
      pend_q <= 1'b0;
      armed_q <= 1'b0;
      have_prev_q <= 1'b0;
      have_cross_q <= 1'b0;
      prev_q <= '0;
      since_q <= '0;
      offset_last_q <= '0;
      written_q <= '0;
      head_q <= '0;
      good_q <= '0;
      fe_q <= '0;
      period_avg_q <= '0;
      valid_q <= 1'b0;
      ref_lost_q <= 1'b1;
      math_error_q <= 1'b0;
      updated_q <= 1'b0;
      state_q <= Idle;
    end else begin
      if (strobe_i) begin
        updated_q <= 1'b0;
        pend_q <= 1'b1;
      end
      if (ref_valid_i) begin
        pend_q <= 1'b0;
        prev_q <= ref_i;
        have_prev_q <= 1'b1;
        armed_q <= armed_d;
        since_q <= since_d_q;
        if (crossing) begin
          armed_q <= 1'b0;
          have_cross_q <= 1'b1;
          ref_lost_q <= 1'b0;
          since_q <= '0;
          state_q <= RecipD;
        end else if (have_cross_q && tmo_q) begin
          have_cross_q <= 1'b0;
          good_q <= '0;
          valid_q <= 1'b0;
          ref_lost_q <= 1'b1;
        end
      end else begin
        case (state_q)
          WaitD: if (unit_done_i) state_q <= MulOffset;
          MulOffset: if (unit_grant_i) state_q <= WaitOffset;
          WaitOffset: if (unit_done_i) state_q <= Period;
          Period: state_q <= Range;  // period_q
          Range: begin
            offset_last_q <= offset_q;
            math_error_q <= math_error_q || bad_q;
            state_q <= Idle;
            if (count_q) begin
              if (in_range) begin
                written_q[head_q] <= 1'b1;
                head_q <= ({1'b0, head_q} + 4'd1 >= n_q) ? 3'd0 : head_q + 3'd1;
              end
              good_q <= good_next;
              if (good_next == n_q) state_q <= Sum;
            end
          end
          Sum: if (k_q == n_q) state_q <= MulMean;
          MulMean: if (unit_grant_i) state_q <= WaitMean;
          WaitMean: if (unit_done_i) state_q <= RecipP;
          RecipP: if (unit_grant_i) state_q <= WaitP;
          WaitP: if (unit_done_i) state_q <= MulFe;
          MulFe: if (unit_grant_i) state_q <= WaitFe;
          WaitFe: begin
            if (unit_done_i) begin
              fe_q <= fe;
              valid_q <= 1'b1;
              updated_q <= 1'b1;
              math_error_q <= math_error_q || unit_bad_i;
              state_q <= Idle;
            end
          end
          RecipD: if (unit_grant_i) state_q <= WaitD;
          default: state_q <= Idle;
        endcase
        if (state_q == WaitMean && unit_done_i) period_avg_q <= mean;
      end
    end
  end

  // Datapath registers of the step and the crossing in flight: no reset
  // (pend_q and state_q say when they hold a value).
  always_ff @(posedge clk_i) begin
    if (strobe_i) begin
      neg_hyst_q <= -hysteresis_i;
      n_q <= n_avg;
      period_min_q <= period_min_i;
      period_max_q <= period_max_i;
      fs_q <= fs_i;
      since_d_q <= since_d;
      tmo_q <= !since_lt || (have_cross_q && since_inc == timeout_i);
    end
    if (ref_valid_i && crossing) begin
      r_q <= ref_i;
      d_q <= {{25{ref_i[23]}}, ref_i, 15'd0} - {{25{prev_q[23]}}, prev_q, 15'd0};
      since_x_q <= since_d_q[15:0];
      count_q <= have_cross_q && !tmo_q;
    end
    if (state_q == WaitD && unit_done_i) bad_q <= unit_bad_i;
    if (state_q == WaitOffset && unit_done_i) offset_q <= offset;
    if (state_q == Period) period_q <= period;
    if (state_q == Range) begin
      sum_q <= '0;
      k_q <= '0;
    end
    if (state_q == Sum) begin
      k_q <= k_q + 4'd1;
      if (k_q != 4'd0) sum_q <= sum_q + {{4{entry[47]}}, entry};
    end
  end

  assign busy_o = pend_q || state_q != Idle;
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
  // A step belongs to the strobe before it (its configuration and timeout).
  `ATMD_ASSERT(MeterStepAfterStrobe, (ref_valid_i && !clear_i) |-> pend_q, clk_i, rst_ni)
  // The state register holds one of the fourteen states.
  `ATMD_ASSERT(MeterStateLegal, state_q <= Range, clk_i, rst_ni)
  // The shared unit: an operation only while granted, the grant only while requested.
  `ATMD_ASSERT(MeterUnitOnlyGranted, unit_start_o |-> unit_grant_i, clk_i, rst_ni)
  `ATMD_ASSERT(MeterGrantOnlyRequested, unit_grant_i |-> unit_req_o, clk_i, rst_ni)
  // The crossing's averaging length is the clamped 1..8 (the ring and 2^44 / N table).
  `ATMD_ASSERT(MeterAverageInRange, (state_q != Idle) |-> (n_q >= 4'd1 && n_q <= 4'd8),
               clk_i, rst_ni)
  // An estimate is never valid while the reference is reported lost.
  `ATMD_ASSERT(MeterValidNotLost, valid_o |-> !ref_lost_o, clk_i, rst_ni)

endmodule

`default_nettype wire
