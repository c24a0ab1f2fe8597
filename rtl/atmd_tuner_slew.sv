// SPDX-License-Identifier: Apache-2.0
// The core's correction arithmetic around the self-tuner, bit-exact to
// hls/atmd_core.hpp (DefaultFormats, slow_t S = Q20.44):
//
//   settle_i: settled_o = correction_distance(applied, target, fe) <=
//             slew_budget(13) && !sat                  (core_step's test)
//   slew_i:   applied_o = slewed_correction's new applied for n periods,
//             bad_o = its math error (a saturated distance: applied kept;
//             or a bad reciprocal)
//
//   d.re = sat(t.s - a.s); w = S(S(fe) x 1/50); d.im = S(w x sat(t.b - a.b))
//   cmag(d): normalize (the larger |.| to [1, 2], 2^e), m2 = S(n.re^2) +
//            S(n.im^2), sqrt (atmd_tuner_sqrt), x 2^e (left: saturate and
//            flag, right: round half up)
//   budget = S(slew_step x n), n = min(periods, 13), exact then saturated
//   dist <= budget: applied = target; else k = S(budget x 1/dist),
//            a.s += S(d.re x k), a.b += S(sat(t.b - a.b) x k) (saturating)
//
// Every S x S product is A x B + 2^43 >>> 44, saturated to 64 b (AP_RND,
// AP_SAT), on this block's own atmd_wide_unit (6 clocks a product, 47 the
// reciprocal): the core's unit is the engine's and the meter's for most of
// each period (the engine's run is about 8 400 of its 9 000-clock budget),
// and the tuner's unit is busy in its step, which this block's results
// precede (the settled test) or follow (the slew). Clocks: settle 4
// products + sqrt + 5 = 90 from the start's clock to done_o; a slew at most 160
// (a partial one: 90 + reciprocal + 3 products; 155 measured).
`default_nettype none
`include "atmd_assert.svh"

module atmd_tuner_slew (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               settle_i,      // start the settled test
  input  logic               slew_i,        // start a slew
  input  logic signed [39:0] fe_i,          // Q8.32, taken at the start
  input  logic signed [63:0] app_s_i,       // applied, Q20.44, taken at the start
  input  logic signed [63:0] app_b_i,
  input  logic signed [63:0] tgt_s_i,       // target (correction_at), Q20.44
  input  logic signed [63:0] tgt_b_i,
  input  logic signed [63:0] slew_step_i,   // Q20.44, held until done_o
  input  logic         [3:0] periods_i,     // min(slew_periods, 13), taken at the start
  output logic               busy_o,
  output logic               done_o,        // one clock; the results hold
  output logic               settled_o,
  output logic signed [63:0] app_s_o,
  output logic signed [63:0] app_b_o,
  output logic               bad_o
);

  localparam logic signed [63:0] SMax = {1'b0, {63{1'b1}}};
  localparam logic signed [63:0] SMin = {1'b1, 63'd0};
  localparam logic signed [63:0] SC50 = 64'sd351843720888;  // ratio<S>(1, 50)
  localparam logic signed [63:0] Half = 64'sd8796093022208;  // 2^43

  function automatic logic signed [63:0] sub64(input logic signed [63:0] a, input logic signed [63:0] b);
    logic signed [64:0] s;
    s = {a[63], a} - {b[63], b};
    sub64 = (s[64] != s[63]) ? (s[64] ? SMin : SMax) : s[63:0];
  endfunction
  function automatic logic signed [63:0] add64(input logic signed [63:0] a, input logic signed [63:0] b);
    logic signed [64:0] s;
    s = {a[63], a} + {b[63], b};
    add64 = (s[64] != s[63]) ? (s[64] ? SMin : SMax) : s[63:0];
  endfunction
  // A product's S: (a b + 2^43) >>> 44, saturated.
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic signed [63:0] rs(input logic [127:0] p);  // p[43:0]: below the result
    logic signed [83:0] q;
    q = $signed(p[127:44]);
    if (q > 84'(SMax)) rs = SMax;
    else if (q < -84'sh8000000000000000) rs = SMin;
    else rs = q[63:0];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  typedef enum logic [3:0] {
    StIdle, StW, StDim, StNorm, StSq1, StSq2, StRoot, StScale, StBudget, StDecide, StRecip,
    StK, StPs, StPb, StDone
  } state_e;
  state_e state_q;

  logic               slew_q, sat_q, bad_q, settled_q;
  logic         [3:0] n_q;
  logic signed [63:0] ts_q, tb_q;
  logic signed [63:0] dre_q, db_q, dim_q, nim_q, sq1_q, dist_q, budget_q, k_q;
  logic signed [63:0] as_q, ab_q;
  logic signed  [7:0] e_q;  // p - 44, -44..19
  logic         [6:0] p_q;  // the larger magnitude's leading one

  // The unit and the root
  logic               u_start, u_recip, u_done, u_bad;
  logic signed [63:0] u_a, u_b, u_y;
  logic       [127:0] u_p;
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_wide_unit u_unit (
    .clk_i, .rst_ni, .clear_i(1'b0), .start_i(u_start), .recip_i(u_recip), .a_i(u_a), .b_i(u_b),
    .bias_i(u_recip ? 64'sd0 : Half), .f_i(6'd44), .busy_o(), .done_o(u_done), .p_o(u_p),
    .y_o(u_y), .bad_o(u_bad)
  );
  logic               sq_start, sq_done;
  logic signed [63:0] sq_y;
  atmd_tuner_sqrt u_sqrt (
    .clk_i, .rst_ni, .start_i(sq_start), .x_i(add64(sq1_q, rs(u_p))), .busy_o(),
    .done_o(sq_done), .y_o(sq_y)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  // normalize: the leading one of max(|d.re|, |d.im|) (65-bit magnitudes)
  logic [64:0] mre, mim, mmax;
  logic  [6:0] lead;
  logic signed [63:0] u_p_dim;
  assign u_p_dim = rs(u_p);
  assign mre = dre_q[63] ? 65'(-{dre_q[63], dre_q}) : {1'b0, dre_q};
  assign mim = u_p_dim[63] ? 65'(-{u_p_dim[63], u_p_dim}) : {1'b0, u_p_dim};
  assign mmax = mre > mim ? mre : mim;
  always_comb begin
    lead = 7'h7f;  // none
    for (int b = 0; b < 65; b++)
      if (mmax[b]) lead = 7'(b);
  end
  // raw 2^(44 - p): left exact, right rounded half up (p <= 63: at most 19)
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic signed [63:0] norm_shift(input logic signed [63:0] r, input logic [6:0] p);
    logic signed [65:0] t;
    if (p <= 7'd44) begin
      norm_shift = r <<< (7'd44 - p);
    end else begin
      t = ($signed({{2{r[63]}}, r}) + (66'sd1 <<< (p - 7'd45))) >>> (p - 7'd44);  // arithmetic
      norm_shift = t[63:0];  // |.| <= 2: t's top bits are its sign
    end
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  // x 2^e for x >= 0 (the root): left saturates (flagged), right rounds half up
  logic signed [63:0] scaled;
  logic               scale_sat;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [64:0] t;  // the right shift's sum; bit 64 shifted out (s >= 1)
  /* verilator lint_on UNUSEDSIGNAL */
  always_comb begin
    scale_sat = 1'b0;
    t = '0;
    if (!e_q[7]) begin
      if (e_q != 8'sd0 && (sq_y >>> (6'd63 - 6'(e_q))) != 64'sd0) begin
        scaled = SMax;
        scale_sat = 1'b1;
      end else begin
        scaled = sq_y <<< e_q[5:0];
      end
    end else begin
      t = ({1'b0, sq_y} + (65'd1 << (6'(-e_q) - 6'd1))) >> 6'(-e_q);
      scaled = t[63:0];
    end
  end

  always_comb begin
    u_start = 1'b0;
    u_recip = 1'b0;
    u_a = '0;
    u_b = '0;
    sq_start = 1'b0;
    case (state_q)
      StIdle: if (settle_i || slew_i) begin
        u_start = 1'b1;  // w = S(fe) x 1/50
        u_a = {{12{fe_i[39]}}, fe_i, 12'd0};
        u_b = SC50;
      end
      StW: if (u_done) begin
        u_start = 1'b1;  // d.im = w x (t.b - a.b)
        u_a = rs(u_p);
        u_b = db_q;
      end
      StNorm: begin
        u_start = p_q != 7'h7f;  // n.re^2
        u_a = norm_shift(dre_q, p_q);
        u_b = norm_shift(dre_q, p_q);
      end
      StSq1: if (u_done) begin
        u_start = 1'b1;
        u_a = nim_q;
        u_b = nim_q;
      end
      StSq2: sq_start = u_done;
      StBudget: begin
        u_start = 1'b1;
        u_a = slew_step_i;
        u_b = {16'd0, n_q, 44'd0};
      end
      StDecide: if (u_done && slew_q && !sat_q && !(dist_q <= rs(u_p))) begin
        u_start = 1'b1;
        u_recip = 1'b1;
        u_a = dist_q;
      end
      StRecip: if (u_done) begin
        u_start = 1'b1;
        u_a = budget_q;
        u_b = u_y;
      end
      StK: if (u_done) begin
        u_start = 1'b1;
        u_a = dre_q;
        u_b = rs(u_p);
      end
      StPs: if (u_done) begin
        u_start = 1'b1;
        u_a = db_q;
        u_b = k_q;
      end
      default: ;
    endcase
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      slew_q <= 1'b0;
      sat_q <= 1'b0;
      bad_q <= 1'b0;
      settled_q <= 1'b0;
      n_q <= '0;
      {ts_q, tb_q} <= '0;
      {dre_q, db_q, dim_q, nim_q, sq1_q, dist_q, budget_q, k_q} <= '0;
      {as_q, ab_q} <= '0;
      e_q <= '0;
      p_q <= '0;
    end else begin
      case (state_q)
        StIdle: if (settle_i || slew_i) begin
          slew_q <= slew_i;
          sat_q <= 1'b0;
          bad_q <= 1'b0;
          ts_q <= tgt_s_i;
          tb_q <= tgt_b_i;
          n_q <= settle_i ? 4'd13 : periods_i;
          dre_q <= sub64(tgt_s_i, app_s_i);
          db_q <= sub64(tgt_b_i, app_b_i);
          as_q <= app_s_i;
          ab_q <= app_b_i;
          state_q <= StW;
        end
        StW: if (u_done) state_q <= StDim;
        StDim: if (u_done) begin
          dim_q <= u_p_dim;
          p_q <= lead;
          state_q <= StNorm;
        end
        StNorm: begin
          if (p_q == 7'h7f) begin
            dist_q <= '0;  // cmag(0) = 0
            state_q <= StBudget;
          end else begin
            nim_q <= norm_shift(dim_q, p_q);
            e_q <= 8'(p_q) - 8'sd44;
            state_q <= StSq1;
          end
        end
        StSq1: if (u_done) begin
          sq1_q <= rs(u_p);
          state_q <= StSq2;
        end
        StSq2: if (u_done) state_q <= StRoot;
        StRoot: if (sq_done) state_q <= StScale;
        StScale: begin
          dist_q <= scaled;
          sat_q <= scale_sat;
          state_q <= StBudget;
        end
        StBudget: state_q <= StDecide;
        StDecide: if (u_done) begin
          budget_q <= rs(u_p);
          settled_q <= dist_q <= rs(u_p) && !sat_q;
          if (!slew_q) begin
            state_q <= StDone;
          end else if (sat_q) begin
            bad_q <= 1'b1;  // applied kept
            state_q <= StDone;
          end else if (dist_q <= rs(u_p)) begin
            as_q <= ts_q;  // within the budget: the target itself
            ab_q <= tb_q;
            state_q <= StDone;
          end else begin
            state_q <= StRecip;
          end
        end
        StRecip: if (u_done) begin
          bad_q <= bad_q | u_bad;
          state_q <= StK;
        end
        StK: if (u_done) begin
          k_q <= rs(u_p);
          state_q <= StPs;
        end
        StPs: if (u_done) begin
          as_q <= add64(as_q, rs(u_p));
          state_q <= StPb;
        end
        StPb: if (u_done) begin
          ab_q <= add64(ab_q, rs(u_p));
          state_q <= StDone;
        end
        default: state_q <= StIdle;  // StDone: one clock
      endcase
    end
  end

  assign busy_o = state_q != StIdle;
  assign done_o = state_q == StDone;
  assign settled_o = settled_q;
  assign app_s_o = as_q;
  assign app_b_o = ab_q;
  assign bad_o = bad_q;

  `ATMD_ASSERT(SlewOneAtATime, (settle_i || slew_i) |-> (state_q == StIdle && !(settle_i && slew_i)),
               clk_i, rst_ni)

endmodule

`default_nettype wire
