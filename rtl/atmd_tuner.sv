// SPDX-License-Identifier: Apache-2.0
// The self-tuner, bit-exact to hls/tuner.hpp (TunerT<DefaultFormats>): one
// step_i strobe is one TunerT::step(); the configuration is TunerConfig's
// fields as raw bits on ports (held stable between configure_i strobes);
// freeze, reset to design, per-bin table load and save, and correction_at()
// at corr_fe_i, recomputed by the block whenever corr_fe_i or the table
// changes. Every rounding is the ap_fixed types' AP_RND (add half an LSB of
// the kept bits, floor) and every narrowing saturates (AP_SAT), never wraps.
//
// Hardware: one signed 64 x 16 limb multiplier with its reciprocal
// (atmd_wide_unit: a second instance next to the core's; a product takes 6
// clocks, a reciprocal 47), the sine source with its own 16 x 21 product
// (atmd_tuner_sine, ROM rtl/generated/atmd_tuner_sine_rom.svh), a
// bit-serial square root beside the products (atmd_tuner_sqrt, 56 clocks),
// the table in block RAM (atmd_ram_1r1w, 257 x 192 b: stiffness, beta and
// the reflex's floor per bin) with a valid bit per bin (a reset to design
// clears the table in one clock); a bin not valid reads as the fill, the
// bin nearer fe of the last pair written (fill_stiff_q, fill_beta_q). The per-look arithmetic, add_damping()
// and correction_at() are a micro-program (below, PcLook, PcDamp, PcCorr)
// over a register file of 32 Q20.44 words (two banks of distributed RAM);
// the per-sample and per-period work is a fixed sequence of states.
//
// Formats (TunerFormats in hls/tuner.hpp, atmd_formats.hpp; why each):
//   fe, window, tolerance, quarter bin   Q8.32   (40 b, freq_t: +-128 Hz, 2.3e-10 Hz)
//   table_a, absorber_a                   Q4.44   (48 b, lpf_state_t: the low-pass output)
//   sin, cos                              Q2.23   (25 b, ref_t: +-1 needs the 2nd integer
//                                                  bit; 2^-23 below the 1.2e-6 interpolation)
//   phase                                 48-bit turns (wraps: the turn itself)
//   phase rate                            UQ34.30 (64 b: Ts 2^48 to 0.5 LSB of 2^-48 turns)
//   the engine's values (S)               Q20.44  (64 b, slow_t: one format, one multiplier)
//   acc (one period's phasor)             Q17.47  (64 b, acc_t: 2^12 samples of |a| < 8 < 2^15;
//                                                  2^-47 finer than a's 2^-44)
//   sum (the lock-in's phasor sums)       Q29.47  (76 b, sum_t: 2^12 periods, acc added exactly)
//   table_sq (sum of |table phasor|^2)    UQ46.78 (124 b, sq_t: keeps m Q - |S0|^2's digits)
//   block power (sum of absorber a^2)     UQ28.64 (92 b, power_t: 92 + 32 = 124 b with growth)
//   growth                                UQ4.28  (32 b, growth_t: 1 < g <= 10, 4e-9)
//
// Datapath per sample (each product on the 64 x 16 multiplier, its bias the
// half LSB of the bits it keeps):
//
//   a (Q4.44, 48 b) x cos (Q2.23, 25 b) = Q6.67 (73 b) --+2^19, >>20--> Q17.47
//        acc.re = sat64(acc.re + .)      acc.im = sat64(acc.im - (a x sin))
//   a2 (48 b) x a2 (48 b) = Q8.88 (96 b) --+2^23, >>24--> UQ28.64 (92 b)
//        power = sat92(power + .)
// per period:
//   acc x acc = Q34.94 (128 b) --+2^15, >>16--> UQ46.78; re^2 + im^2 exact
//        table_sq = sat124(table_sq + .);  sum = sat76(sum + acc)
// per block: power > prev x growth, exact: prev (92 b) = hi 2^46 + lo,
//   hi x g, lo x g (46 x 32 b each), compared with power 2^28 (124 b)
// per fe change (refresh_rate): fe x rate (40 x 64 b, Q42.62 +2^61 >>62)
//   -> inc (48 b, 0..2^48-1); 1 / S(fe) (reciprocal); fs x 1/fe (S x S)
//   -> period = round(.) (16 b, 0..65535); settle = settle_periods x period
// per look (micro-program): S x S = Q40.88 (128 b) --+2^43, >>>44--> sat64
//   (Q20.44); S x integer (the lock-in length) exact, sat64; add, subtract
//   sat64; 1/x (atmd_reciprocal, 41 significant bits); normalize (leading
//   one, barrel shift: sum_t or S pairs to [1, 2] x 2^e, rounded half up);
//   scale by 2^k (left: saturate, right: round half up); sqrt.
//
// Timing (40 MHz, 800 clocks a period). A product is 6 clocks on the unit
// (7 in the program: its issue), a reciprocal 47 (48), the square root 56
// beside them, a normalize 3, a bin read 2, every other step 1. Worst case
// of one step, step_i to done_o: 753 clocks = 132 before the look's program
// (refresh_rate 66: fe x rate, 1/fe, fs x 1/fe, settle x period; the sine
// 8; five lock-in products 30; the period's two squares 12; the block's
// growth test 13) + 621 in it (the longest path: q measured, an update whose
// step is clamped to max_step, a pair with a bin not learned: the shift's
// two words). correction_at() after it: 34 clocks (it runs whenever
// corr_fe_i or the table changed, the block otherwise idle). Step and correction: 788 < 800 clocks with the
// clock back to idle (testbench/rtl_tuner_test.cpp checks every step
// against these bounds). A step without a period end takes at most 107
// clocks, one that ends a period but no block 119.
//
// A look the noise gate refuses restarts the lock-in (no settle) when it
// was the longest or when the lock-in began within the holdoff after the
// last event (since_q < holdoff + samples: golden_model/controller/
// tuner.hpp, "Transients"); since_q counts the engaged samples since the
// last restart for a cause (engaging, an fe restart, a host command) and is
// kept by the gate's own (ARestart0) and after the tuner's own update or
// reflex (ARestartStep): one jump condition.
//
// The gate decides with x = noise_c2 q (c_m^2 q >= 1: no update); a look that
// passes moves by step (1 - shrink_ratio x) = step (1 - s^2 q) (atmd_units.h,
// atmd_tuner_shrink_ratio): one product, 7 clocks of the 618.
//
// Integration: the block has its own wide unit (a second 64 x 16
// multiplier and reciprocal beside atmd_wide_unit in the core). The core
// drives corr_fe_i with the estimate in force (est.fe), waits for
// corr_valid_o (the correction for its `settled` test and the engine's
// inputs), then gives step_i the TunerSample of that period (fe = est.fe).
`default_nettype none
`include "atmd_assert.svh"

module atmd_tuner #(
  parameter int MaxBins = 257  // kTunerMaxBins
) (
  input  logic               clk_i,
  input  logic               rst_ni,
  // TunerConfig, raw bits (host/tuner_config.hpp), taken at configure_i and
  // read from the ports in between: hold them stable.
  input  logic               cfg_enable_i,
  input  logic               cfg_relative_i,
  input  logic        [63:0] cfg_phase_rate_i,   // UQ34.30
  input  logic signed [63:0] cfg_fs_hz_i,        // Q20.44
  input  logic signed [39:0] cfg_window_lo_i,    // Q8.32
  input  logic signed [39:0] cfg_window_hi_i,
  input  logic signed [39:0] cfg_window_edge_tol_i,
  input  logic signed [39:0] cfg_quarter_bin_i,
  input  logic signed [63:0] cfg_inv_bin_i,      // Q20.44
  input  logic        [15:0] cfg_bins_i,
  input  logic        [15:0] cfg_periods_i,
  input  logic        [15:0] cfg_max_periods_i,
  input  logic        [15:0] cfg_settle_periods_i,
  input  logic        [31:0] cfg_holdoff_samples_i,
  input  logic signed [63:0] cfg_step_i,         // Q20.44 from here on
  input  logic signed [63:0] cfg_noise_c2_i,
  input  logic signed [63:0] cfg_shrink_ratio_i,
  input  logic signed [63:0] cfg_max_step_i,
  input  logic signed [63:0] cfg_max_s_i,
  input  logic signed [63:0] cfg_max_b_i,
  input  logic signed [63:0] cfg_reflex_beta_i,
  input  logic        [31:0] cfg_growth_i,       // UQ4.28
  input  logic signed [63:0] cfg_k2_n_i,
  input  logic signed [63:0] cfg_m2_n_i,
  input  logic signed [63:0] cfg_c2_n_i,
  // Control, one-clock strobes while busy_o is low (one at a time):
  input  logic               configure_i,        // TunerT::configure()
  input  logic               freeze_i,           // set_frozen(true)
  input  logic               unfreeze_i,         // set_frozen(false)
  input  logic               reset_to_design_i,  // reset_to_design()
  // One TunerT::step(): the TunerSample fields, taken at step_i.
  input  logic               step_i,
  input  logic signed [47:0] table_a_i,          // Q4.44
  input  logic signed [47:0] absorber_a_i,       // Q4.44
  input  logic signed [39:0] fe_i,               // Q8.32
  input  logic               engaged_i,
  input  logic               limited_i,
  input  logic               beta_clamped_i,
  output logic               busy_o,
  output logic               done_o,             // one clock: the step is done
  output logic               updated_o,          // its result (held to the next step)
  output logic        [15:0] step_clocks_o,      // clocks from step_i to done_o, last step
  // correction_at(corr_fe_i) on the table in force: valid while corr_valid_o
  input  logic signed [39:0] corr_fe_i,          // Q8.32
  output logic               corr_valid_o,
  output logic signed [63:0] corr_stiff_o,       // Q20.44 [gamma_n units]
  output logic signed [63:0] corr_beta_o,        // Q20.44 [beta_n units]
  // Table access, one bin at a time, while busy_o is low: tab_we_i loads
  // (the value clamped to the table's bounds, the floor cleared, the lock-in
  // restarted: load_table() one bin at a time), tab_re_i reads (save_table());
  // tab_ack_o a clock (load) or two (read) later, tab_stiff_o, tab_beta_o
  // held. Bins at or past bins_o are ignored (a read gives 0, 0).
  input  logic               tab_we_i,
  input  logic               tab_re_i,
  input  logic         [8:0] tab_bin_i,
  input  logic signed [63:0] tab_stiff_i,
  input  logic signed [63:0] tab_beta_i,
  output logic               tab_ack_o,
  output logic signed [63:0] tab_stiff_o,
  output logic signed [63:0] tab_beta_o,
  // Status (TunerT's accessors)
  output logic         [8:0] bins_o,
  output logic               frozen_o,
  output logic        [31:0] updates_o,
  output logic        [31:0] reflexes_o,
  output logic        [31:0] looks_o,
  output logic signed [63:0] last_error_re_o,    // Q20.44
  output logic signed [63:0] last_error_im_o,
  output logic signed [63:0] last_noise_o
);

  localparam logic signed [63:0] SMax = {1'b0, {63{1'b1}}};
  localparam logic signed [63:0] SMin = {1'b1, 63'd0};
  localparam logic signed [63:0] SOne = 64'sd17592186044416;     // 2^44
  localparam logic signed [63:0] SC50 = 64'sd351843720888;       // ratio<S>(1, 50)
  localparam logic signed [63:0] SC5 = 64'sd3518437208883;       // ratio<S>(1, 5)
  localparam logic signed [63:0] NoFloor = SMin;                 // TunerT::no_floor()

  // ---------------------------------------------------------------------------
  // Saturating and rounding helpers (Yosys 0.23: no `return`)
  // ---------------------------------------------------------------------------
  function automatic logic signed [63:0] sat64(input logic signed [127:0] v);
    if (v > 128'(SMax)) sat64 = SMax;
    else if (v < -128'sh8000000000000000) sat64 = SMin;
    else sat64 = v[63:0];
  endfunction
  function automatic logic signed [63:0] add64(input logic signed [63:0] a, input logic signed [63:0] b);
    logic signed [64:0] s;
    s = {a[63], a} + {b[63], b};
    add64 = (s[64] != s[63]) ? (s[64] ? SMin : SMax) : s[63:0];
  endfunction
  function automatic logic signed [63:0] sub64(input logic signed [63:0] a, input logic signed [63:0] b);
    logic signed [64:0] s;
    s = {a[63], a} - {b[63], b};
    sub64 = (s[64] != s[63]) ? (s[64] ? SMin : SMax) : s[63:0];
  endfunction
  function automatic logic signed [75:0] add76(input logic signed [75:0] a, input logic signed [75:0] b);
    logic signed [76:0] s;
    s = {a[75], a} + {b[75], b};
    add76 = (s[76] != s[75]) ? (s[76] ? {1'b1, 75'd0} : {1'b0, {75{1'b1}}}) : s[75:0];
  endfunction
  function automatic logic signed [75:0] sub76(input logic signed [75:0] a, input logic signed [75:0] b);
    logic signed [76:0] s;
    s = {a[75], a} - {b[75], b};
    sub76 = (s[76] != s[75]) ? (s[76] ? {1'b1, 75'd0} : {1'b0, {75{1'b1}}}) : s[75:0];
  endfunction
  function automatic logic signed [39:0] sub40(input logic signed [39:0] a, input logic signed [39:0] b);
    logic signed [40:0] s;
    s = {a[39], a} - {b[39], b};
    sub40 = (s[40] != s[39]) ? (s[40] ? {1'b1, 39'd0} : {1'b0, {39{1'b1}}}) : s[39:0];
  endfunction
  function automatic logic signed [39:0] add40(input logic signed [39:0] a, input logic signed [39:0] b);
    logic signed [40:0] s;
    s = {a[39], a} + {b[39], b};
    add40 = (s[40] != s[39]) ? (s[40] ? {1'b1, 39'd0} : {1'b0, {39{1'b1}}}) : s[39:0];
  endfunction
  // clamp(x, bound): TunerT::clamp (-bound saturating).
  function automatic logic signed [63:0] clamp64(input logic signed [63:0] x, input logic signed [63:0] bound);
    logic signed [63:0] nb;
    nb = sub64(64'sd0, bound);
    if (x > bound) clamp64 = bound;
    else if (x < nb) clamp64 = nb;
    else clamp64 = x;
  endfunction
  // Leading one of x (> 0), as a binary search (7 levels of wide ORs, not a
  // 128-deep priority chain); 0 for x = 0 (the callers test for zero apart).
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic [6:0] lead1(input logic [127:0] x);
    logic [127:0] v;
    logic [6:0]   p;
    v = x;
    p = '0;
    if (|v[127:64]) begin p[6] = 1'b1; v = {64'd0, v[127:64]}; end
    if (|v[63:32]) begin p[5] = 1'b1; v = {32'd0, v[127:32]}; end
    if (|v[31:16]) begin p[4] = 1'b1; v = {16'd0, v[127:16]}; end
    if (|v[15:8]) begin p[3] = 1'b1; v = {8'd0, v[127:8]}; end
    if (|v[7:4]) begin p[2] = 1'b1; v = {4'd0, v[127:4]}; end
    if (|v[3:2]) begin p[1] = 1'b1; v = {2'd0, v[127:2]}; end
    if (v[1]) p[0] = 1'b1;
    lead1 = p;
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  // shift_raw<S>(raw, sh) for a 77-bit signed raw whose shift cannot
  // overflow (normalize: the larger lands in [1, 2]), to 2^(44 - p): left
  // for p <= 44, right rounded half up above.
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic signed [63:0] norm_shift(input logic signed [76:0] r, input logic [6:0] p);
    // One right shifter for both directions: y = floor(r 2^(45 - p)), and
    // (y + 1) / 2 is r 2^(44 - p) exact for p <= 44 (y even) and rounded
    // half up for p > 44 (y = r >> (p - 45)).
    logic signed [121:0] y;
    logic signed [65:0]  h;
    y = $signed({r, 45'd0}) >>> p;
    h = $signed(y[65:0]) + 66'sd1;
    norm_shift = h[64:1];
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  // scale_pow2<S>(x, k) for x in S: left saturates, right rounds half up.
  // {over, value}, at 65 bits: left, r 2^k fits iff shifting back restores
  // r; right, (r + 2^(s-1)) >> s = ((r >> (s-1)) + 1) >> 1 (0 from s = 64).
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic signed [64:0] scale64(input logic signed [63:0] r, input logic signed [7:0] k);
    logic signed [63:0] l, back;
    logic signed [64:0] h;
    logic [6:0] s;
    logic over;
    l = '0;
    back = '0;
    h = '0;
    s = 7'(-k);
    if (!k[7]) begin
      l = r <<< k[5:0];
      back = l >>> k[5:0];
      over = (k >= 8'sd63) ? r != 64'sd0 : back != r;
      scale64 = over ? {1'b1, (r > 64'sd0) ? SMax : SMin} : {1'b0, l};
    end else begin
      h = ($signed({r[63], r}) >>> (s - 7'd1)) + 65'sd1;
      scale64 = (s >= 7'd64) ? 65'sd0 : {1'b0, h[64:1]};
    end
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */

  // ---------------------------------------------------------------------------
  // State (TunerT's members)
  // ---------------------------------------------------------------------------
  logic               enable_q, frozen_q, prev_none_q, cached_q;
  logic [8:0]         bins_q;
  logic [MaxBins-1:0] valid_q;          // bin written since the last clear
  // What a bin not valid reads as: the last bin written (its stiffness and
  // beta; TunerT::stiff_at), cleared with the valid bits.
  logic signed [63:0] fill_stiff_q, fill_beta_q;
  logic signed [63:0] pend_stiff_q, pend_beta_q;  // the pair's first write, until its second
  logic               upper_q;                    // W >= 1/2 at the last locate: bin i0 + 1 nearer
  logic [47:0]        phase_q, inc_q;
  logic signed [63:0] acc_q [4];        // table re, im; absorber re, im (Q17.47)
  logic signed [75:0] sum_q [4];        // Q29.47
  logic [123:0]       table_sq_q;       // UQ46.78
  logic [91:0]        power_q, prev_power_q;  // UQ28.64
  logic [31:0]        limited_q, samples_q, engaged_q;
  logic [31:0]        since_q;          // engaged samples since the last restart for a cause
  logic [31:0]        reflexes_q, updates_q, looks_q;
  logic [31:0]        n_q, period_n_q, periods_q, settle_q, block_n_q, blocks_q;
  logic signed [39:0] fe_start_q, cached_fe_q;
  logic [15:0]        period_q;
  logic [31:0]        settle_prod_q;    // settle_periods x period (the restart's settle)

  // The step's inputs
  logic signed [47:0] ta_q, aa_q;
  logic signed [39:0] fe_q;
  logic               engaged_in_q, limited_in_q, clamped_in_q;
  logic               inside_q, updated_q;

  // The micro-program's registers
  // The register file: 32 Q20.44 words in two banks of distributed RAM
  // (even and odd registers), one write port each, so that a pair (re, im
  // of a normalize, stiffness and beta of a bin) is written in one clock;
  // read at the operand fields a, b, d. No reset: every word is written
  // before it is read (PREV and LSTEP only count once prev_none is clear,
  // which the same look's writes precede). The outputs' words are copied
  // into flops as they are written.
  logic [63:0]        rf_e [16];
  logic [63:0]        rf_o [16];
  logic               w1_en, w2_en;   // this clock's writes (two: different banks)
  logic [4:0]         w1_a, w2_a;
  logic signed [63:0] w1_d, w2_d;
  logic signed [63:0] lere_q, leim_q, noise_q, cs_q, cb_q;
  logic [1:0]         ms_q;           // a multi-clock operation's step
  logic [6:0]         npos_q;         // normalize: the leading one
  logic               nzero_q;
  logic [7:0]         pc_q;
  logic [8:0]         i0_q;             // locate(): the bin below fe
  logic signed [7:0]  ed_q, e0_q, em_q; // normalize exponents
  logic               dzero_q, tmoves_q, magz_q, sat_q, bad_q, moved_q;
  logic               was_limited_q, last_look_q;
  logic               rd_valid_q;       // the bin read is valid (else 0, 0, no floor)
  logic [4:0]         rd_dst_q;

  // The correction in force
  logic signed [39:0] corr_fe_q;
  logic               corr_dirty_q;

  // Per-step scratch
  logic [2:0]         li_q;             // lock-in product 0..4
  logic [110:0]       sq1_q;            // acc.re^2, UQ46.78 (< 2^110 + 1)
  logic [77:0]        glo_q;            // prev.lo x growth
  logic [15:0]        clocks_q, step_clocks_q;
  logic               tab_ack_q;
  logic signed [63:0] tab_stiff_q, tab_beta_q;

  typedef enum logic [4:0] {
    StIdle, StChk, StRf1, StRf2, StRf3, StRf4, StGate, StSample, StSine, StLock, StPer1, StPer2,
    StBlk, StGrow1, StGrow2, StMicro, StMwait, StFin, StSave
  } state_e;
  state_e state_q;

  // ---------------------------------------------------------------------------
  // Units: the multiplier and reciprocal, the sine, the square root, the table
  // ---------------------------------------------------------------------------
  logic               u_start, u_recip, u_done, u_bad;
  /* verilator lint_off UNUSEDSIGNAL */
  logic               u_busy;  // read by an assertion only
  /* verilator lint_on UNUSEDSIGNAL */
  logic signed [63:0] u_a, u_b, u_bias, u_y;
  logic       [127:0] u_p;
  atmd_wide_unit u_unit (
    .clk_i, .rst_ni, .clear_i(1'b0), .start_i(u_start), .recip_i(u_recip), .a_i(u_a), .b_i(u_b),
    .bias_i(u_bias), .f_i(6'd44), .busy_o(u_busy), .done_o(u_done), .p_o(u_p), .y_o(u_y),
    .bad_o(u_bad)
  );
  logic signed [127:0] u_ps;
  assign u_ps = $signed(u_p);

  logic               sine_start, sine_done;
  logic signed [24:0] sin_v, cos_v;
  atmd_tuner_sine u_sine (
    .clk_i, .rst_ni, .start_i(sine_start), .phase_i(phase_q[47:16]), .done_o(sine_done),
    .s_o(sin_v), .c_o(cos_v)
  );

  logic               sq_start, sq_busy;
  logic signed [63:0] sq_x, sq_y;
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_tuner_sqrt u_sqrt (
    .clk_i, .rst_ni, .start_i(sq_start), .x_i(sq_x), .busy_o(sq_busy), .done_o(), .y_o(sq_y)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  logic         ram_we, ram_re;
  logic [8:0]   ram_waddr, ram_raddr;
  logic [191:0] ram_wdata, ram_rdata;  // stiffness, beta, floor
  atmd_ram_1r1w #(.Words(MaxBins), .Width(192)) u_table (
    .clk_i, .we_i(ram_we), .waddr_i(ram_waddr), .wdata_i(ram_wdata), .re_i(ram_re),
    .raddr_i(ram_raddr), .rdata_o(ram_rdata)
  );

  // ---------------------------------------------------------------------------
  // The micro-program: {op, d (rf), a, b (0..31 rf, 32.. constants), c, target}
  // ---------------------------------------------------------------------------
  localparam logic [4:0] OpMul = 5'd1, OpMuli = 5'd2, OpAdd = 5'd3, OpSub = 5'd4,
                         OpRecip = 5'd5, OpSqrt = 5'd6, OpSqwait = 5'd7, OpJmp = 5'd8,
                         OpNormd = 5'd9, OpNorms0 = 5'd10, OpNormc = 5'd11, OpScale = 5'd12,
                         OpScaleq = 5'd13, OpMax0 = 5'd14, OpLocate = 5'd15, OpClamp = 5'd16,
                         OpFmax = 5'd17, OpMin = 5'd18, OpRdbin = 5'd19, OpWrbin = 5'd20,
                         OpAct = 5'd21, OpNeq = 5'd22;
  // Jump conditions (c of OpJmp)
  localparam logic [4:0] JAlways = 5'd0, JDzero = 5'd1, JAbs = 5'd2, JNoq = 5'd3, JMagz = 5'd4,
                         JSatbad = 5'd5, JNotm = 5'd6, JGe = 5'd7, JShnz = 5'd8, JNotlim = 5'd9,
                         JExtend = 5'd10, JPrevok = 5'd11, JLe = 5'd12, JDbkeep = 5'd13,
                         JHold = 5'd14, JPaired = 5'd15;
  // Actions (c of OpAct)
  localparam logic [4:0] ARestartSet = 5'd0, ARestart0 = 5'd1, ACommit = 5'd2, APrevset = 5'd3,
                         AUpd = 5'd4, ARefl = 5'd5, AFalse = 5'd6, ACorr = 5'd7,
                         ALdfeStart = 5'd8, ALdfeCorr = 5'd9, AMoved0 = 5'd10,
                         ARestartStep = 5'd11;
  // Registers with a fixed role
  localparam logic [4:0] RPrev = 5'd0, RNoise = 5'd2, RLere = 5'd3, RLeim = 5'd4,
                         RCs = 5'd5, RCb = 5'd6, RFe = 5'd7, RW = 5'd9, RDnre = 5'd16,
                         RS0re = 5'd19, RNre = 5'd28;
  localparam logic [7:0] PcLook = 8'd0, PcDamp = 8'd136, PcCorr = 8'd156;

  function automatic logic [34:0] prog(input logic [7:0] pc);
    logic [34:0] u;
    case (pc)
      // LOOK:
      8'd0: u = {OpNormd, 5'd0, 6'd0, 6'd0, 5'd0, 8'd0};  // D = sums (relative: A2 - A1) normalized: DNRE, DNIM, ed
      8'd1: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd1, 8'd135};  // if DZERO(ZERO, ZERO) goto FALSE
      8'd2: u = {OpNorms0, 5'd0, 6'd0, 6'd0, 5'd0, 8'd0};  // S0 normalized: S0RE, S0IM, e0, table moves
      8'd3: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd8, 8'd0};  // LDFE_START
      8'd4: u = {OpMul, 5'd13, 6'd7, 6'd34, 5'd0, 8'd0};  // WN = FE * C50
      8'd5: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd2, 8'd10};  // if ABS(ZERO, ZERO) goto LABS
      8'd6: u = {OpMul, 5'd12, 6'd13, 6'd13, 5'd0, 8'd0};  // T = WN * WN
      8'd7: u = {OpMul, 5'd14, 6'd37, 6'd12, 5'd0, 8'd0};  // KRE = M2C * T
      8'd8: u = {OpAdd, 5'd15, 6'd32, 6'd32, 5'd0, 8'd0};  // KIM = ZERO + ZERO
      8'd9: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd0, 8'd12};  // if ALWAYS(ZERO, ZERO) goto LK
      // LABS:
      8'd10: u = {OpAdd, 5'd14, 6'd36, 6'd32, 5'd0, 8'd0};  // KRE = K2C + ZERO
      8'd11: u = {OpMul, 5'd15, 6'd13, 6'd38, 5'd0, 8'd0};  // KIM = WN * C2C
      // LK:
      8'd12: u = {OpMul, 5'd10, 6'd16, 6'd16, 5'd0, 8'd0};  // X1 = DNRE * DNRE
      8'd13: u = {OpMul, 5'd11, 6'd17, 6'd17, 5'd0, 8'd0};  // X2 = DNIM * DNIM
      8'd14: u = {OpAdd, 5'd10, 6'd10, 6'd11, 5'd0, 8'd0};  // X1 = X1 + X2
      8'd15: u = {OpRecip, 5'd21, 6'd10, 6'd0, 5'd0, 8'd0};  // INV = 1 / X1
      8'd16: u = {OpSub, 5'd18, 6'd32, 6'd17, 5'd0, 8'd0};  // DCIM = ZERO - DNIM
      8'd17: u = {OpMul, 5'd10, 6'd19, 6'd16, 5'd0, 8'd0};  // X1 = S0RE * DNRE
      8'd18: u = {OpMul, 5'd11, 6'd20, 6'd18, 5'd0, 8'd0};  // X2 = S0IM * DCIM
      8'd19: u = {OpSub, 5'd22, 6'd10, 6'd11, 5'd0, 8'd0};  // CRE = X1 - X2
      8'd20: u = {OpMul, 5'd10, 6'd19, 6'd18, 5'd0, 8'd0};  // X1 = S0RE * DCIM
      8'd21: u = {OpMul, 5'd11, 6'd20, 6'd16, 5'd0, 8'd0};  // X2 = S0IM * DNRE
      8'd22: u = {OpAdd, 5'd23, 6'd10, 6'd11, 5'd0, 8'd0};  // CIM = X1 + X2
      8'd23: u = {OpMul, 5'd22, 6'd22, 6'd21, 5'd0, 8'd0};  // CRE = CRE * INV
      8'd24: u = {OpMul, 5'd23, 6'd23, 6'd21, 5'd0, 8'd0};  // CIM = CIM * INV
      8'd25: u = {OpMul, 5'd10, 6'd14, 6'd22, 5'd0, 8'd0};  // X1 = KRE * CRE
      8'd26: u = {OpMul, 5'd11, 6'd15, 6'd23, 5'd0, 8'd0};  // X2 = KIM * CIM
      8'd27: u = {OpSub, 5'd24, 6'd10, 6'd11, 5'd0, 8'd0};  // ENRE = X1 - X2
      8'd28: u = {OpMul, 5'd10, 6'd14, 6'd23, 5'd0, 8'd0};  // X1 = KRE * CIM
      8'd29: u = {OpMul, 5'd11, 6'd15, 6'd22, 5'd0, 8'd0};  // X2 = KIM * CRE
      8'd30: u = {OpAdd, 5'd25, 6'd10, 6'd11, 5'd0, 8'd0};  // ENIM = X1 + X2
      8'd31: u = {OpScale, 5'd26, 6'd24, 6'd0, 5'd0, 8'd0};  // ERE = ENRE 2^(e0 - ed)
      8'd32: u = {OpScale, 5'd27, 6'd25, 6'd0, 5'd0, 8'd0};  // EIM = ENIM 2^(e0 - ed)
      8'd33: u = {OpNormc, 5'd0, 6'd24, 6'd25, 5'd0, 8'd0};  // ENRE, ENIM normalized: NRE, NIM, em (zero: |E| = 0)
      8'd34: u = {OpAdd, 5'd30, 6'd32, 6'd32, 5'd0, 8'd0};  // MAG = ZERO + ZERO
      8'd35: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd4, 8'd40};  // if MAGZ(ZERO, ZERO) goto LQ
      8'd36: u = {OpMul, 5'd10, 6'd28, 6'd28, 5'd0, 8'd0};  // X1 = NRE * NRE
      8'd37: u = {OpMul, 5'd11, 6'd29, 6'd29, 5'd0, 8'd0};  // X2 = NIM * NIM
      8'd38: u = {OpAdd, 5'd14, 6'd10, 6'd11, 5'd0, 8'd0};  // M2 = X1 + X2
      8'd39: u = {OpSqrt, 5'd0, 6'd14, 6'd0, 5'd0, 8'd0};  // sqrt(M2) started (into MAGR)
      // LQ:
      8'd40: u = {OpAdd, 5'd31, 6'd32, 6'd32, 5'd0, 8'd0};  // Q = ZERO + ZERO
      8'd41: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd3, 8'd52};  // if NOQ(ZERO, ZERO) goto LQD
      8'd42: u = {OpScaleq, 5'd16, 6'd0, 6'd0, 5'd0, 8'd0};  // QN = table_sq 2^(-2 e0) in S
      8'd43: u = {OpMul, 5'd10, 6'd19, 6'd19, 5'd0, 8'd0};  // X1 = S0RE * S0RE
      8'd44: u = {OpMul, 5'd11, 6'd20, 6'd20, 5'd0, 8'd0};  // X2 = S0IM * S0IM
      8'd45: u = {OpAdd, 5'd17, 6'd10, 6'd11, 5'd0, 8'd0};  // S02 = X1 + X2
      8'd46: u = {OpMuli, 5'd18, 6'd16, 6'd0, 5'd0, 8'd0};  // NUM = QN * periods
      8'd47: u = {OpSub, 5'd18, 6'd18, 6'd17, 5'd0, 8'd0};  // NUM = NUM - S02
      8'd48: u = {OpMax0, 5'd18, 6'd18, 6'd0, 5'd0, 8'd0};  // NUM = max(NUM, 0)
      8'd49: u = {OpMuli, 5'd10, 6'd17, 6'd0, 5'd1, 8'd0};  // X1 = S02 * periods - 1
      8'd50: u = {OpRecip, 5'd10, 6'd10, 6'd0, 5'd0, 8'd0};  // X1 = 1 / X1
      8'd51: u = {OpMul, 5'd31, 6'd18, 6'd10, 5'd0, 8'd0};  // Q = NUM * X1
      // LQD:
      8'd52: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd4, 8'd58};  // if MAGZ(ZERO, ZERO) goto LMZ
      8'd53: u = {OpSqwait, 5'd15, 6'd0, 6'd0, 5'd0, 8'd0};  // MAGR = sqrt(M2)
      8'd54: u = {OpSqrt, 5'd0, 6'd31, 6'd0, 5'd0, 8'd0};  // sqrt(Q) started (into SQ)
      8'd55: u = {OpScale, 5'd30, 6'd15, 6'd0, 5'd1, 8'd0};  // MAG = MAGR 2^em
      8'd56: u = {OpScale, 5'd30, 6'd30, 6'd0, 5'd0, 8'd0};  // MAG = MAG 2^(e0 - ed)
      8'd57: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd0, 8'd59};  // if ALWAYS(ZERO, ZERO) goto LCHK
      // LMZ:
      8'd58: u = {OpSqrt, 5'd0, 6'd31, 6'd0, 5'd0, 8'd0};  // sqrt(Q) started (into SQ)
      // LCHK:
      8'd59: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd5, 8'd133};  // if SATBAD(ZERO, ZERO) goto LBAD
      8'd60: u = {OpAct, 5'd0, 6'd26, 6'd27, 5'd2, 8'd0};  // COMMIT: LERE, LEIM = ERE, EIM; looks + 1
      8'd61: u = {OpAdd, 5'd22, 6'd32, 6'd32, 5'd0, 8'd0};  // SHRINK = ZERO + ZERO
      8'd62: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd6, 8'd67};  // if NOTM(ZERO, ZERO) goto LSH
      8'd63: u = {OpMul, 5'd10, 6'd40, 6'd31, 5'd0, 8'd0};  // X1 = NOISEC2 * Q
      8'd64: u = {OpJmp, 5'd0, 6'd10, 6'd33, 5'd7, 8'd67};  // if GE(X1, ONE) goto LSH
      8'd65: u = {OpMul, 5'd10, 6'd48, 6'd10, 5'd0, 8'd0};  // X1 = SHRINKR * X1 (s^2 q)
      8'd66: u = {OpSub, 5'd22, 6'd33, 6'd10, 5'd0, 8'd0};  // SHRINK = ONE - X1
      // LSH:
      8'd67: u = {OpJmp, 5'd0, 6'd22, 6'd32, 5'd8, 8'd75};  // if SHNZ(SHRINK, ZERO) goto LUPD
      8'd68: u = {OpSqwait, 5'd21, 6'd0, 6'd0, 5'd0, 8'd0};  // SQ = sqrt(Q)
      8'd69: u = {OpMul, 5'd2, 6'd30, 6'd21, 5'd0, 8'd0};  // NOISE = MAG * SQ
      8'd70: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd9, 8'd72};  // if NOTLIM(ZERO, ZERO) goto LNL
      8'd71: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd0, 8'd136};  // if ALWAYS(ZERO, ZERO) goto DAMP
      // LNL:
      8'd72: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd10, 8'd135};  // if EXTEND(ZERO, ZERO) goto FALSE
      8'd73: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd1, 8'd0};  // RESTART0 (look_again: since kept)
      8'd74: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd0, 8'd135};  // if ALWAYS(ZERO, ZERO) goto FALSE
      // LUPD:
      8'd75: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd11, 8'd0};  // RESTART_STEP (since kept)
      8'd76: u = {OpMul, 5'd12, 6'd1, 6'd35, 5'd0, 8'd0};  // T = LSTEP * C5
      8'd77: u = {OpSub, 5'd10, 6'd0, 6'd30, 5'd0, 8'd0};  // X1 = PREV - MAG
      8'd78: u = {OpJmp, 5'd0, 6'd10, 6'd12, 5'd11, 8'd82};  // if PREVOK(X1, T) goto LOK
      8'd79: u = {OpSqwait, 5'd21, 6'd0, 6'd0, 5'd0, 8'd0};  // SQ = sqrt(Q)
      8'd80: u = {OpMul, 5'd2, 6'd30, 6'd21, 5'd0, 8'd0};  // NOISE = MAG * SQ
      8'd81: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd0, 8'd136};  // if ALWAYS(ZERO, ZERO) goto DAMP
      // LOK:
      8'd82: u = {OpAct, 5'd0, 6'd30, 6'd0, 5'd3, 8'd0};  // PREVSET: PREV = MAG, a previous measurement
      8'd83: u = {OpMul, 5'd23, 6'd39, 6'd22, 5'd0, 8'd0};  // K = STEP * SHRINK
      8'd84: u = {OpSub, 5'd24, 6'd32, 6'd23, 5'd0, 8'd0};  // NK = ZERO - K
      8'd85: u = {OpMul, 5'd25, 6'd26, 6'd24, 5'd0, 8'd0};  // DRE = ERE * NK
      8'd86: u = {OpMul, 5'd28, 6'd27, 6'd24, 5'd0, 8'd0};  // DIM = EIM * NK
      8'd87: u = {OpMul, 5'd29, 6'd23, 6'd30, 5'd0, 8'd0};  // DMAG = K * MAG
      8'd88: u = {OpSqwait, 5'd21, 6'd0, 6'd0, 5'd0, 8'd0};  // SQ = sqrt(Q)
      8'd89: u = {OpMul, 5'd2, 6'd30, 6'd21, 5'd0, 8'd0};  // NOISE = MAG * SQ
      8'd90: u = {OpJmp, 5'd0, 6'd29, 6'd41, 5'd12, 8'd96};  // if LE(DMAG, MAXSTEP) goto LST
      8'd91: u = {OpRecip, 5'd10, 6'd29, 6'd0, 5'd0, 8'd0};  // X1 = 1 / DMAG
      8'd92: u = {OpMul, 5'd10, 6'd41, 6'd10, 5'd0, 8'd0};  // X1 = MAXSTEP * X1
      8'd93: u = {OpMul, 5'd25, 6'd25, 6'd10, 5'd0, 8'd0};  // DRE = DRE * X1
      8'd94: u = {OpMul, 5'd28, 6'd28, 6'd10, 5'd0, 8'd0};  // DIM = DIM * X1
      8'd95: u = {OpAdd, 5'd29, 6'd41, 6'd32, 5'd0, 8'd0};  // DMAG = MAXSTEP + ZERO
      // LST:
      8'd96: u = {OpAdd, 5'd1, 6'd29, 6'd32, 5'd0, 8'd0};  // LSTEP = DMAG + ZERO
      8'd97: u = {OpRecip, 5'd10, 6'd13, 6'd0, 5'd0, 8'd0};  // X1 = 1 / WN
      8'd98: u = {OpMul, 5'd19, 6'd28, 6'd10, 5'd0, 8'd0};  // DB = DIM * X1
      8'd99: u = {OpJmp, 5'd0, 6'd19, 6'd32, 5'd13, 8'd101};  // if DBKEEP(DB, ZERO) goto LLOC
      8'd100: u = {OpAdd, 5'd19, 6'd32, 6'd32, 5'd0, 8'd0};  // DB = ZERO + ZERO
      // LLOC:
      8'd101: u = {OpSub, 5'd8, 6'd7, 6'd45, 5'd0, 8'd0};  // U = FE - WLO
      8'd102: u = {OpMul, 5'd8, 6'd8, 6'd46, 5'd0, 8'd0};  // U = U * INVBIN
      8'd103: u = {OpLocate, 5'd0, 6'd8, 6'd0, 5'd0, 8'd0};  // i0, W from U
      8'd104: u = {OpSub, 5'd20, 6'd33, 6'd9, 5'd0, 8'd0};  // W0 = ONE - W
      8'd105: u = {OpMul, 5'd10, 6'd20, 6'd20, 5'd0, 8'd0};  // X1 = W0 * W0
      8'd106: u = {OpMul, 5'd11, 6'd9, 6'd9, 5'd0, 8'd0};  // X2 = W * W
      8'd107: u = {OpAdd, 5'd10, 6'd10, 6'd11, 5'd0, 8'd0};  // X1 = X1 + X2
      8'd108: u = {OpRecip, 5'd10, 6'd10, 6'd0, 5'd0, 8'd0};  // X1 = 1 / X1
      8'd109: u = {OpMul, 5'd14, 6'd20, 6'd10, 5'd0, 8'd0};  // F0 = W0 * X1
      8'd110: u = {OpMul, 5'd15, 6'd9, 6'd10, 5'd0, 8'd0};  // F1 = W * X1
      8'd111: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd15, 8'd114};  // if PAIRED(ZERO, ZERO) goto LSPL
      8'd112: u = {OpAdd, 5'd14, 6'd33, 6'd32, 5'd0, 8'd0};  // F0 = ONE + ZERO (a bin not learned: shift both)
      8'd113: u = {OpAdd, 5'd15, 6'd33, 6'd32, 5'd0, 8'd0};  // F1 = ONE + ZERO
      // LSPL:
      8'd114: u = {OpRdbin, 5'd16, 6'd0, 6'd0, 5'd0, 8'd0};  // BS0, BB0 = bin i0 + 0 (its floor: FLOOR)
      8'd115: u = {OpMul, 5'd10, 6'd14, 6'd25, 5'd0, 8'd0};  // X1 = F0 * DRE
      8'd116: u = {OpAdd, 5'd10, 6'd16, 6'd10, 5'd0, 8'd0};  // X1 = BS0 + X1
      8'd117: u = {OpClamp, 5'd10, 6'd10, 6'd42, 5'd0, 8'd0};  // X1 = clamp(X1, max_s)
      8'd118: u = {OpMul, 5'd11, 6'd14, 6'd19, 5'd0, 8'd0};  // X2 = F0 * DB
      8'd119: u = {OpAdd, 5'd11, 6'd17, 6'd11, 5'd0, 8'd0};  // X2 = BB0 + X2
      8'd120: u = {OpClamp, 5'd11, 6'd11, 6'd43, 5'd0, 8'd0};  // X2 = clamp(X2, max_b)
      8'd121: u = {OpFmax, 5'd11, 6'd11, 6'd47, 5'd0, 8'd0};  // X2 = max(X2, the floor read)
      8'd122: u = {OpWrbin, 5'd0, 6'd10, 6'd11, 5'd2, 8'd0};  // bin i0 + 0 = X1, X2, the floor read
      8'd123: u = {OpRdbin, 5'd16, 6'd0, 6'd0, 5'd1, 8'd0};  // BS0, BB0 = bin i0 + 1 (its floor: FLOOR)
      8'd124: u = {OpMul, 5'd10, 6'd15, 6'd25, 5'd0, 8'd0};  // X1 = F1 * DRE
      8'd125: u = {OpAdd, 5'd10, 6'd16, 6'd10, 5'd0, 8'd0};  // X1 = BS0 + X1
      8'd126: u = {OpClamp, 5'd10, 6'd10, 6'd42, 5'd0, 8'd0};  // X1 = clamp(X1, max_s)
      8'd127: u = {OpMul, 5'd11, 6'd15, 6'd19, 5'd0, 8'd0};  // X2 = F1 * DB
      8'd128: u = {OpAdd, 5'd11, 6'd17, 6'd11, 5'd0, 8'd0};  // X2 = BB0 + X2
      8'd129: u = {OpClamp, 5'd11, 6'd11, 6'd43, 5'd0, 8'd0};  // X2 = clamp(X2, max_b)
      8'd130: u = {OpFmax, 5'd11, 6'd11, 6'd47, 5'd0, 8'd0};  // X2 = max(X2, the floor read)
      8'd131: u = {OpWrbin, 5'd0, 6'd10, 6'd11, 5'd3, 8'd0};  // bin i0 + 1 = X1, X2, the floor read
      8'd132: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd4, 8'd0};  // UPD
      // LBAD:
      8'd133: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd0, 8'd0};  // RESTART_SET
      8'd134: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd0, 8'd135};  // if ALWAYS(ZERO, ZERO) goto FALSE
      // FALSE:
      8'd135: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd6, 8'd0};  // FALSE
      // DAMP:
      8'd136: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd11, 8'd0};  // RESTART_STEP (since kept)
      8'd137: u = {OpJmp, 5'd0, 6'd32, 6'd32, 5'd14, 8'd135};  // if HOLD(ZERO, ZERO) goto FALSE
      8'd138: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd8, 8'd0};  // LDFE_START
      8'd139: u = {OpSub, 5'd8, 6'd7, 6'd45, 5'd0, 8'd0};  // U = FE - WLO
      8'd140: u = {OpMul, 5'd8, 6'd8, 6'd46, 5'd0, 8'd0};  // U = U * INVBIN
      8'd141: u = {OpLocate, 5'd0, 6'd8, 6'd0, 5'd0, 8'd0};  // i0, W from U
      8'd142: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd10, 8'd0};  // MOVED0
      8'd143: u = {OpRdbin, 5'd16, 6'd0, 6'd0, 5'd0, 8'd0};  // BS0, BB0 = bin i0 + 0 (its floor: FLOOR)
      8'd144: u = {OpAdd, 5'd10, 6'd17, 6'd44, 5'd0, 8'd0};  // X1 = BB0 + REFLEX
      8'd145: u = {OpMin, 5'd10, 6'd10, 6'd43, 5'd0, 8'd0};  // X1 = min(X1, max_b)
      8'd146: u = {OpNeq, 5'd0, 6'd10, 6'd17, 5'd0, 8'd0};  // moved |= X1 != BB0
      8'd147: u = {OpFmax, 5'd11, 6'd10, 6'd47, 5'd0, 8'd0};  // X2 = max(X1, the floor read)
      8'd148: u = {OpWrbin, 5'd11, 6'd16, 6'd10, 5'd0, 8'd0};  // bin i0 + 0 = BS0, X1, floor X2
      8'd149: u = {OpRdbin, 5'd16, 6'd0, 6'd0, 5'd1, 8'd0};  // BS0, BB0 = bin i0 + 1 (its floor: FLOOR)
      8'd150: u = {OpAdd, 5'd10, 6'd17, 6'd44, 5'd0, 8'd0};  // X1 = BB0 + REFLEX
      8'd151: u = {OpMin, 5'd10, 6'd10, 6'd43, 5'd0, 8'd0};  // X1 = min(X1, max_b)
      8'd152: u = {OpNeq, 5'd0, 6'd10, 6'd17, 5'd0, 8'd0};  // moved |= X1 != BB0
      8'd153: u = {OpFmax, 5'd11, 6'd10, 6'd47, 5'd0, 8'd0};  // X2 = max(X1, the floor read)
      8'd154: u = {OpWrbin, 5'd11, 6'd16, 6'd10, 5'd1, 8'd0};  // bin i0 + 1 = BS0, X1, floor X2
      8'd155: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd5, 8'd0};  // REFL
      // CORR:
      8'd156: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd9, 8'd0};  // LDFE_CORR
      8'd157: u = {OpSub, 5'd8, 6'd7, 6'd45, 5'd0, 8'd0};  // U = FE - WLO
      8'd158: u = {OpMul, 5'd8, 6'd8, 6'd46, 5'd0, 8'd0};  // U = U * INVBIN
      8'd159: u = {OpLocate, 5'd0, 6'd8, 6'd0, 5'd0, 8'd0};  // i0, W from U
      8'd160: u = {OpRdbin, 5'd16, 6'd0, 6'd0, 5'd0, 8'd0};  // BS0, BB0 = bin i0
      8'd161: u = {OpRdbin, 5'd21, 6'd0, 6'd0, 5'd1, 8'd0};  // BS1, BB1 = bin i0 + 1
      8'd162: u = {OpSub, 5'd10, 6'd21, 6'd16, 5'd0, 8'd0};  // X1 = BS1 - BS0
      8'd163: u = {OpMul, 5'd10, 6'd9, 6'd10, 5'd0, 8'd0};  // X1 = W * X1
      8'd164: u = {OpAdd, 5'd5, 6'd16, 6'd10, 5'd0, 8'd0};  // CS = BS0 + X1
      8'd165: u = {OpSub, 5'd11, 6'd22, 6'd17, 5'd0, 8'd0};  // X2 = BB1 - BB0
      8'd166: u = {OpMul, 5'd11, 6'd9, 6'd11, 5'd0, 8'd0};  // X2 = W * X2
      8'd167: u = {OpAdd, 5'd6, 6'd17, 6'd11, 5'd0, 8'd0};  // CB = BB0 + X2
      8'd168: u = {OpAct, 5'd0, 6'd0, 6'd0, 5'd7, 8'd0};  // CORR
      default: u = {OpAct, 5'd0, 6'd0, 6'd0, AFalse, 8'd0};
    endcase
    prog = u;
  endfunction

  logic [34:0]        uop;
  logic [4:0]         op, ud, uc;
  logic [5:0]         ua, ub;
  logic [7:0]         ut;
  assign uop = prog(pc_q);
  assign op = uop[34:30];
  assign ud = uop[29:25];
  assign ua = uop[24:19];
  assign ub = uop[18:13];
  assign uc = uop[12:8];
  assign ut = uop[7:0];

  // Operands: the register file or a constant / configuration word.
  logic signed [63:0] wlo_s;
  assign wlo_s = {{12{cfg_window_lo_i[39]}}, cfg_window_lo_i, 12'd0};
  function automatic logic signed [63:0] cst(input logic [4:0] i, input logic signed [63:0] k2,
                                              input logic signed [63:0] m2,
                                              input logic signed [63:0] c2,
                                              input logic signed [63:0] st,
                                              input logic signed [63:0] nc2,
                                              input logic signed [63:0] mst,
                                              input logic signed [63:0] ms,
                                              input logic signed [63:0] mb,
                                              input logic signed [63:0] rb,
                                              input logic signed [63:0] wl,
                                              input logic signed [63:0] ib,
                                              input logic signed [63:0] fl,
                                              input logic signed [63:0] sr);
    case (i)
      5'd1: cst = SOne;
      5'd2: cst = SC50;
      5'd3: cst = SC5;
      5'd4: cst = k2;
      5'd5: cst = m2;
      5'd6: cst = c2;
      5'd7: cst = st;
      5'd8: cst = nc2;
      5'd9: cst = mst;
      5'd10: cst = ms;
      5'd11: cst = mb;
      5'd12: cst = rb;
      5'd13: cst = wl;
      5'd14: cst = ib;
      5'd15: cst = fl;
      5'd16: cst = sr;
      default: cst = 64'sd0;
    endcase
  endfunction
  // The floor of the bin read last (the RAM's word holds until the next read).
  logic signed [63:0] floor_rd;
  assign floor_rd = rd_valid_q ? $signed(ram_rdata[63:0]) : NoFloor;
  logic signed [63:0] opa, opb, opd, rfa, rfb, rfd;
  assign rfa = ua[0] ? rf_o[ua[4:1]] : rf_e[ua[4:1]];
  assign rfb = ub[0] ? rf_o[ub[4:1]] : rf_e[ub[4:1]];
  assign rfd = ud[0] ? rf_o[ud[4:1]] : rf_e[ud[4:1]];
  assign opa = ua[5] ? cst(ua[4:0], cfg_k2_n_i, cfg_m2_n_i, cfg_c2_n_i, cfg_step_i, cfg_noise_c2_i,
                           cfg_max_step_i, cfg_max_s_i, cfg_max_b_i, cfg_reflex_beta_i, wlo_s,
                           cfg_inv_bin_i, floor_rd, cfg_shrink_ratio_i) : rfa;
  assign opb = ub[5] ? cst(ub[4:0], cfg_k2_n_i, cfg_m2_n_i, cfg_c2_n_i, cfg_step_i, cfg_noise_c2_i,
                           cfg_max_step_i, cfg_max_s_i, cfg_max_b_i, cfg_reflex_beta_i, wlo_s,
                           cfg_inv_bin_i, floor_rd, cfg_shrink_ratio_i) : rfb;
  assign opd = rfd;

  // scale_pow2<S>(opa, k): c = 0 by e0 - ed, c = 1 by em ({saturated, value})
  logic signed [64:0] sc_out;
  assign sc_out = scale64(opa, uc[0] ? em_q : e0_q - ed_q);

  // Jump condition
  logic jump, young;
  assign young = {1'b0, since_q} < {1'b0, cfg_holdoff_samples_i} + {1'b0, samples_q};
  always_comb begin
    case (uc)
      JAlways: jump = 1'b1;
      JDzero: jump = dzero_q;
      JAbs: jump = !cfg_relative_i;
      JNoq: jump = !(tmoves_q && periods_q > 32'd1);
      JMagz: jump = magz_q;
      JSatbad: jump = sat_q || bad_q;
      JNotm: jump = !tmoves_q;
      JGe: jump = opa >= opb;
      JShnz: jump = opa != 64'sd0;
      JNotlim: jump = !was_limited_q;
      // Extend the lock-in: neither the longest nor one that began within the
      // holdoff after an event (TunerT::look(): since < holdoff + samples).
      JExtend: jump = !last_look_q && !young;
      JPrevok: jump = !was_limited_q || prev_none_q || opa >= opb;
      JLe: jump = opa <= opb;
      JDbkeep: jump = !((clamped_in_q || was_limited_q) && opa < 64'sd0);
      JHold: jump = engaged_q < cfg_holdoff_samples_i;
      JPaired: jump = valid_q[i0_q] && valid_q[i0_q + 9'd1];  // both bins of the split learned
      default: jump = 1'b0;
    endcase
  end

  // Normalize (two clocks: the pair taken, then leading one and shift)
  logic signed [76:0] nre_q, nim_q, nsel_re, nsel_im;
  logic [76:0]        nabs_re, nabs_im, nmax;
  logic [6:0]         npos;
  logic               nzero;
  logic signed [7:0]  nexp;
  logic signed [63:0] nout_re, nout_im;
  logic signed [75:0] d_re, d_im;
  assign d_re = cfg_relative_i ? sub76(sum_q[2], sum_q[0]) : sum_q[2];
  assign d_im = cfg_relative_i ? sub76(sum_q[3], sum_q[1]) : sum_q[3];
  always_comb begin
    case (op)
      OpNormd: begin
        nsel_re = {d_re[75], d_re};
        nsel_im = {d_im[75], d_im};
      end
      OpNorms0: begin
        nsel_re = {sum_q[0][75], sum_q[0]};
        nsel_im = {sum_q[1][75], sum_q[1]};
      end
      default: begin
        nsel_re = {{13{opa[63]}}, opa};
        nsel_im = {{13{opb[63]}}, opb};
      end
    endcase
    nabs_re = nre_q[76] ? 77'(-nre_q) : nre_q;
    nabs_im = nim_q[76] ? 77'(-nim_q) : nim_q;
    nmax = nabs_re > nabs_im ? nabs_re : nabs_im;
    npos = lead1({51'd0, nmax});
    nzero = nmax == 77'd0;
    // (the leading one registered: npos_q, nzero_q, a clock after the pair)
    nexp = $signed({1'b0, npos_q}) - ((op == OpNormc) ? 8'sd44 : 8'sd47);
    nout_re = nzero_q ? 64'sd0 : norm_shift(nre_q, npos_q);
    nout_im = nzero_q ? 64'sd0 : norm_shift(nim_q, npos_q);
  end

  // scale_pow2<S>(table_sq, -2 e0): UQ46.78 to Q20.44, saturating. The
  // overflow tests by the leading one (no 124-bit shifter for them): left by
  // sh, x 2^sh >= 2^63 iff lead + sh >= 63; right by s, rounded half up,
  // y = x >> (s - 1), (y + 1) / 2 > SMax iff y >= 2^64 - 1.
  logic signed [7:0]  qsh;
  logic [6:0]         qs, qlead;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [123:0]       qy;  // only its low 65 bits: the rest is the leading one's test
  logic [64:0]        qr;  // < 2^63 + 1: bit 64 is 0
  /* verilator lint_on UNUSEDSIGNAL */
  logic               qbig;
  logic signed [63:0] qn;
  always_comb begin
    qsh = -(e0_q <<< 1) - 8'sd34;
    qs = 7'(-qsh);
    qlead = lead1({4'd0, table_sq_q});
    qy = table_sq_q >> (qs - 7'd1);
    qr = ({1'b0, qy[63:0]} + 65'd1) >> 1;
    qbig = table_sq_q != 124'd0 && {1'b0, qlead} >= {1'b0, qs} + 8'd64;
    if (!qsh[7]) begin
      if (table_sq_q != 124'd0 && {1'b0, qlead} + {1'b0, qsh[6:0]} >= 8'd63) qn = SMax;
      else qn = $signed(table_sq_q[63:0] << qsh[6:0]);
    end else begin
      qn = (qbig || qy[64] || qr[63]) ? SMax : $signed(qr[63:0]);
    end
  end

  // locate(): u clamped to [0, bins - 1], k = floor(u) <= bins - 2, w = u - k
  logic signed [63:0] lu, ltop, luc, lw;
  logic [8:0]         lk, lbm2;
  always_comb begin
    lu = opa;  // U
    ltop = {11'd0, bins_q - 9'd1, 44'd0};
    luc = lu < 64'sd0 ? 64'sd0 : (lu > ltop ? ltop : lu);
    lbm2 = bins_q - 9'd2;
    lk = luc[52:44];
    if (lk > lbm2) lk = lbm2;
    lw = luc - {11'd0, lk, 44'd0};
  end

  // refresh_rate(): inc = round(fe rate), period = round(fs / fe)
  logic signed [127:0] rate_p;
  logic signed [65:0]  inc_r;
  logic [47:0]         inc_d;
  logic signed [63:0]  fs_over_fe, fe_s;
  logic signed [64:0]  per_r;
  logic [15:0]         period_d;
  assign fe_s = {{12{fe_q[39]}}, fe_q, 12'd0};
  always_comb begin
    // The multiplier reads rate as signed: add fe 2^64 back when its top bit is set.
    rate_p = u_ps + (cfg_phase_rate_i[63] ? {{24{fe_q[39]}}, fe_q, 64'd0} : 128'sd0);
    inc_r = 66'(rate_p >>> 62);
    inc_d = inc_r < 66'sd0 ? 48'd0 : (inc_r > 66'sh0ffffffffffff ? 48'hffffffffffff : inc_r[47:0]);
    fs_over_fe = sat64(u_ps >>> 44);
    per_r = ($signed({fs_over_fe[63], fs_over_fe}) + 65'sd8796093022208) >>> 44;
    period_d = per_r < 65'sd0 ? 16'd0 : (per_r > 65'sd65535 ? 16'hffff : per_r[15:0]);
  end

  // The step's window test
  logic in_window;
  assign in_window = fe_q >= sub40(cfg_window_lo_i, cfg_window_edge_tol_i) &&
                  fe_q <= add40(cfg_window_hi_i, cfg_window_edge_tol_i);
  logic signed [39:0] df, ndf;
  assign df = sub40(fe_q, fe_start_q);
  assign ndf = sub40(40'sd0, df);

  // Lock-in products: operands by index, results rounded as their formats
  logic signed [63:0] lock_a, lock_b, lock_bias;
  logic [2:0]         lsel;  // the product to issue: the first, or the one after li_q
  always_comb begin
    lsel = (state_q == StLock) ? li_q + 3'd1 : 3'd0;
    case (lsel)
      3'd0: begin lock_a = 64'(ta_q); lock_b = 64'(cos_v); end
      3'd1: begin lock_a = 64'(ta_q); lock_b = 64'(sin_v); end
      3'd2: begin lock_a = 64'(aa_q); lock_b = 64'(cos_v); end
      3'd3: begin lock_a = 64'(aa_q); lock_b = 64'(sin_v); end
      default: begin lock_a = 64'(aa_q); lock_b = 64'(aa_q); end
    endcase
    lock_bias = (lsel == 3'd4) ? 64'sd8388608 : 64'sd524288;  // 2^23, 2^19
  end
  logic signed [63:0] x_acc;
  logic [91:0]        x_pow;
  logic [110:0]       x_sq;
  logic [111:0]       sq_sum;
  logic [124:0]       sq_tot;
  logic [92:0]        pow_tot;
  /* verilator lint_off UNUSEDSIGNAL */
  logic signed [127:0] p20;
  /* verilator lint_on UNUSEDSIGNAL */
  assign p20 = u_ps >>> 20;
  assign x_acc = p20[63:0];
  assign x_pow = u_p[115:24];
  assign x_sq = u_p[126:16];
  assign sq_sum = {1'b0, sq1_q} + {1'b0, x_sq};
  assign sq_tot = {1'b0, table_sq_q} + 125'(sq_sum);
  assign pow_tot = {1'b0, power_q} + {1'b0, x_pow};

  // The growth test: power 2^28 > prev x growth (exact, 124 b)
  logic [91:0]  pv;
  logic [124:0] g_tot;
  logic         growing;
  assign pv = (prev_power_q == 92'd0) ? power_q : prev_power_q;
  assign g_tot = {u_p[77:0], 46'd0} + {47'd0, glo_q};
  assign growing = {5'd0, power_q, 28'd0} > g_tot;

  // A restart (TunerT::restart) this clock, and its settle count; rs_keep:
  // the noise gate's fresh lock-in (look_again) or the restart after the
  // tuner's own step (restart_after_step), which keep since_q
  logic        rs_en, rs_keep;
  logic [31:0] rs_settle;
  assign rs_keep = state_q == StMicro && op == OpAct && (uc == ARestart0 || uc == ARestartStep);

  // was_limited: 100 limited > samples
  logic [38:0] lim100;
  assign lim100 = {limited_q, 6'd0} + {1'b0, limited_q, 5'd0} + {5'd0, limited_q, 2'd0};

  logic idle_corr;  // the correction is to be recomputed
  assign idle_corr = corr_dirty_q || corr_fe_q != corr_fe_i;

  logic [8:0] bins_cfg;
  assign bins_cfg = cfg_bins_i < 16'd2 ? 9'd2 : (cfg_bins_i > 16'(MaxBins) ? 9'(MaxBins) : cfg_bins_i[8:0]);

  // ---------------------------------------------------------------------------
  // The unit, the sqrt and the RAM, driven by the state
  // ---------------------------------------------------------------------------
  logic need_refresh;
  assign need_refresh = in_window && !(cached_q && fe_q == cached_fe_q);
  logic [8:0] bin_addr;
  assign bin_addr = i0_q + {8'd0, uc[0]};
  always_comb begin
    u_start = 1'b0;
    u_recip = 1'b0;
    u_a = '0;
    u_b = '0;
    u_bias = '0;
    sine_start = 1'b0;
    sq_start = 1'b0;
    sq_x = opa;
    ram_we = 1'b0;
    ram_re = 1'b0;
    ram_waddr = bin_addr;
    ram_raddr = bin_addr;
    ram_wdata = {opa, opb, uc[1] ? floor_rd : opd};
    rs_en = 1'b0;
    rs_settle = '0;
    case (state_q)
      StIdle: begin
        if (!step_i && !configure_i && !freeze_i && !unfreeze_i && !reset_to_design_i) begin
          if (tab_we_i) begin
            ram_we = tab_bin_i < bins_q;
            ram_waddr = tab_bin_i;
            ram_wdata = {clamp64(tab_stiff_i, cfg_max_s_i), clamp64(tab_beta_i, cfg_max_b_i), NoFloor};
            rs_en = tab_bin_i < bins_q;
          end else if (tab_re_i) begin
            ram_re = 1'b1;
            ram_raddr = tab_bin_i;
          end
        end
        if (!step_i && (configure_i || freeze_i || unfreeze_i || reset_to_design_i)) rs_en = 1'b1;
      end
      StChk: begin
        if (enable_q && need_refresh) begin
          u_start = 1'b1;
          u_a = {{24{fe_q[39]}}, fe_q};
          u_b = cfg_phase_rate_i;
          u_bias = 64'sh2000000000000000;  // 2^61
        end
      end
      StRf1: begin
        if (u_done) begin
          u_start = 1'b1;
          u_recip = 1'b1;
          u_a = fe_s;
        end
      end
      StRf2: begin
        if (u_done) begin
          u_start = 1'b1;
          u_a = cfg_fs_hz_i;
          u_b = u_y;
          u_bias = 64'sd8796093022208;  // 2^43
        end
      end
      StRf3: begin
        if (u_done) begin
          u_start = 1'b1;
          u_a = {48'd0, cfg_settle_periods_i};
          u_b = {48'd0, period_d};
        end
      end
      StGate: begin
        if (frozen_q || !engaged_in_q || !inside_q) begin
          rs_en = 1'b1;
          rs_settle = inside_q ? settle_prod_q : 32'd0;
        end else if (settle_q == 32'd0 && !(n_q == 32'd0 && periods_q == 32'd0) &&
                     (df > cfg_quarter_bin_i || ndf > cfg_quarter_bin_i)) begin
          rs_en = 1'b1;
          rs_settle = settle_prod_q;
        end
      end
      StSample: sine_start = 1'b1;
      StSine: begin
        if (sine_done) begin
          u_start = 1'b1;
          u_a = lock_a;
          u_b = lock_b;
          u_bias = lock_bias;
        end
      end
      StLock: begin
        if (u_done) begin
          if (li_q != 3'd4) begin
            u_start = 1'b1;
            u_a = lock_a;
            u_b = lock_b;
            u_bias = lock_bias;
          end else if (n_q + 32'd1 >= period_n_q) begin
            u_start = 1'b1;
            u_a = acc_q[0];
            u_b = acc_q[0];
            u_bias = 64'sd32768;  // 2^15
          end
        end
      end
      StPer1: begin
        if (u_done) begin
          u_start = 1'b1;
          u_a = acc_q[1];
          u_b = acc_q[1];
          u_bias = 64'sd32768;
        end
      end
      StBlk: begin
        u_start = 1'b1;
        u_a = {18'd0, pv[45:0]};
        u_b = {32'd0, cfg_growth_i};
      end
      StGrow1: begin
        if (u_done) begin
          u_start = 1'b1;
          u_a = {18'd0, prev_power_q[91:46]};
          u_b = {32'd0, cfg_growth_i};
        end
      end
      StMicro: begin
        case (op)
          OpMul: begin
            u_start = 1'b1;
            u_a = opa;
            u_b = opb;
            u_bias = 64'sd8796093022208;  // 2^43
          end
          OpMuli: begin
            u_start = 1'b1;
            u_a = opa;
            u_b = {32'd0, uc[0] ? periods_q - 32'd1 : periods_q};
          end
          OpRecip: begin
            u_start = 1'b1;
            u_recip = 1'b1;
            u_a = opa;
          end
          OpSqrt: sq_start = 1'b1;
          OpRdbin: ram_re = 1'b1;
          OpWrbin: ram_we = 1'b1;
          OpAct: begin
            if (uc == ARestartSet || uc == ARestartStep) begin
              rs_en = 1'b1;
              rs_settle = settle_prod_q;
            end
            if (uc == ARestart0) rs_en = 1'b1;
          end
          default: ;
        endcase
      end
      default: ;
    endcase
  end

  // ---------------------------------------------------------------------------
  // The register file's writes: at most two a clock, one in each bank
  // ---------------------------------------------------------------------------
  logic [4:0] norm_base;
  assign norm_base = (op == OpNormc) ? RNre : ((op == OpNorms0) ? RS0re : RDnre);
  always_comb begin
    w1_en = 1'b0;
    w1_a = ud;
    w1_d = '0;
    w2_en = 1'b0;
    w2_a = ud + 5'd1;
    w2_d = '0;
    case (state_q)
      StMicro: begin
        case (op)
          OpAdd: begin
            w1_en = 1'b1;
            w1_d = add64(opa, opb);
          end
          OpSub: begin
            w1_en = 1'b1;
            w1_d = sub64(opa, opb);
          end
          OpSqwait: begin
            w1_en = !sq_busy;
            w1_d = sq_y;
          end
          OpScale: begin
            w1_en = 1'b1;
            w1_d = sc_out[63:0];
          end
          OpScaleq: begin
            w1_en = 1'b1;
            w1_d = qn;
          end
          OpMax0: begin
            w1_en = 1'b1;
            w1_d = opa < 64'sd0 ? 64'sd0 : opa;
          end
          OpLocate: begin
            w1_en = 1'b1;
            w1_a = RW;
            w1_d = lw;
          end
          OpClamp: begin
            w1_en = 1'b1;
            w1_d = clamp64(opa, opb);
          end
          OpFmax: begin
            w1_en = 1'b1;
            w1_d = opa < opb ? opb : opa;
          end
          OpMin: begin
            w1_en = 1'b1;
            w1_d = opa > opb ? opb : opa;
          end
          OpAct: begin
            case (uc)
              ACommit: begin  // last_error = E
                w1_en = 1'b1;
                w1_a = RLere;
                w1_d = opa;
                w2_en = 1'b1;
                w2_a = RLeim;
                w2_d = opb;
              end
              APrevset: begin  // prev_error = |E|
                w1_en = 1'b1;
                w1_a = RPrev;
                w1_d = opa;
              end
              ALdfeStart: begin
                w1_en = 1'b1;
                w1_a = RFe;
                w1_d = {{12{fe_start_q[39]}}, fe_start_q, 12'd0};
              end
              ALdfeCorr: begin
                w1_en = 1'b1;
                w1_a = RFe;
                w1_d = {{12{corr_fe_i[39]}}, corr_fe_i, 12'd0};
              end
              default: ;
            endcase
          end
          default: ;
        endcase
      end
      StMwait: begin
        case (op)
          OpMul, OpMuli, OpRecip: begin
            w1_en = u_done;
            if (op == OpMul) w1_d = sat64(u_ps >>> 44);
            else if (op == OpMuli) w1_d = sat64(u_ps);
            else w1_d = u_y;
          end
          OpRdbin: begin  // stiffness and beta of the bin read (the fill if not valid)
            w1_en = 1'b1;
            w1_a = rd_dst_q;
            w1_d = rd_valid_q ? $signed(ram_rdata[191:128]) : fill_stiff_q;
            w2_en = 1'b1;
            w2_a = rd_dst_q + 5'd1;
            w2_d = rd_valid_q ? $signed(ram_rdata[127:64]) : fill_beta_q;
          end
          default: begin  // a normalize's pair
            w1_en = ms_q == 2'd1;
            w1_a = norm_base;
            w1_d = nout_re;
            w2_en = ms_q == 2'd1;
            w2_a = norm_base + 5'd1;
            w2_d = nout_im;
          end
        endcase
      end
      default: ;
    endcase
  end

  logic        we_e, we_o, w1_e, w2_e;
  logic [3:0]  wa_e, wa_o;
  logic [63:0] wd_e, wd_o;
  assign w1_e = w1_en && !w1_a[0];
  assign w2_e = w2_en && !w2_a[0];
  assign we_e = w1_e || w2_e;
  assign wa_e = w1_e ? w1_a[4:1] : w2_a[4:1];
  assign wd_e = w1_e ? w1_d : w2_d;
  assign we_o = (w1_en && w1_a[0]) || (w2_en && w2_a[0]);
  assign wa_o = (w1_en && w1_a[0]) ? w1_a[4:1] : w2_a[4:1];
  assign wd_o = (w1_en && w1_a[0]) ? w1_d : w2_d;
  always_ff @(posedge clk_i) begin
    if (we_e) rf_e[wa_e] <= wd_e;
    if (we_o) rf_o[wa_o] <= wd_o;
  end

  // ---------------------------------------------------------------------------
  // The sequence
  // ---------------------------------------------------------------------------
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      enable_q <= 1'b0;
      frozen_q <= 1'b0;
      prev_none_q <= 1'b1;
      cached_q <= 1'b0;
      bins_q <= 9'd2;
      valid_q <= '0;
      fill_stiff_q <= '0;
      fill_beta_q <= '0;
      pend_stiff_q <= '0;
      pend_beta_q <= '0;
      upper_q <= 1'b0;
      phase_q <= '0;
      inc_q <= '0;
      for (int k = 0; k < 4; k++) begin
        acc_q[k] <= '0;
        sum_q[k] <= '0;
      end
      table_sq_q <= '0;
      power_q <= '0;
      prev_power_q <= '0;
      limited_q <= '0;
      samples_q <= '0;
      engaged_q <= '0;
      since_q <= '0;
      reflexes_q <= '0;
      updates_q <= '0;
      looks_q <= '0;
      n_q <= '0;
      period_n_q <= '0;
      periods_q <= '0;
      settle_q <= '0;
      block_n_q <= '0;
      blocks_q <= '0;
      fe_start_q <= '0;
      cached_fe_q <= '0;
      period_q <= '0;
      settle_prod_q <= '0;
      ta_q <= '0;
      aa_q <= '0;
      fe_q <= '0;
      engaged_in_q <= 1'b0;
      limited_in_q <= 1'b0;
      clamped_in_q <= 1'b0;
      inside_q <= 1'b0;
      updated_q <= 1'b0;
      lere_q <= '0;
      leim_q <= '0;
      noise_q <= '0;
      cs_q <= '0;
      cb_q <= '0;
      ms_q <= '0;
      npos_q <= '0;
      nzero_q <= 1'b0;
      pc_q <= '0;
      i0_q <= '0;
      ed_q <= '0;
      e0_q <= '0;
      em_q <= '0;
      dzero_q <= 1'b0;
      tmoves_q <= 1'b0;
      magz_q <= 1'b0;
      sat_q <= 1'b0;
      bad_q <= 1'b0;
      moved_q <= 1'b0;
      was_limited_q <= 1'b0;
      last_look_q <= 1'b0;
      rd_valid_q <= 1'b0;
      rd_dst_q <= '0;
      nre_q <= '0;
      nim_q <= '0;
      corr_fe_q <= '0;
      corr_dirty_q <= 1'b1;
      li_q <= '0;
      sq1_q <= '0;
      glo_q <= '0;
      clocks_q <= '0;
      step_clocks_q <= '0;
      tab_ack_q <= 1'b0;
      tab_stiff_q <= '0;
      tab_beta_q <= '0;
    end else begin
      tab_ack_q <= 1'b0;
      if (clocks_q != 16'hffff) clocks_q <= clocks_q + 16'd1;
      case (state_q)
        StIdle: begin
          if (step_i) begin
            ta_q <= table_a_i;
            aa_q <= absorber_a_i;
            fe_q <= fe_i;
            engaged_in_q <= engaged_i;
            limited_in_q <= limited_i;
            clamped_in_q <= beta_clamped_i;
            updated_q <= 1'b0;
            clocks_q <= 16'd1;
            state_q <= StChk;
          end else if (configure_i) begin
            enable_q <= cfg_enable_i;
            cached_q <= 1'b0;
            if (bins_q != bins_cfg) begin
              bins_q <= bins_cfg;
              valid_q <= '0;
              fill_stiff_q <= '0;
              fill_beta_q <= '0;
            end
            corr_dirty_q <= 1'b1;
          end else if (freeze_i || unfreeze_i) begin
            frozen_q <= freeze_i;
            prev_none_q <= 1'b1;
          end else if (reset_to_design_i) begin
            valid_q <= '0;
            fill_stiff_q <= '0;
            fill_beta_q <= '0;
            prev_none_q <= 1'b1;
            corr_dirty_q <= 1'b1;
          end else if (tab_we_i) begin
            if (tab_bin_i < bins_q) valid_q[tab_bin_i] <= 1'b1;
            corr_dirty_q <= 1'b1;
            tab_ack_q <= 1'b1;
          end else if (tab_re_i) begin
            rd_valid_q <= tab_bin_i < bins_q && valid_q[tab_bin_i];
            state_q <= StSave;
          end else if (idle_corr) begin
            if (!enable_q) begin
              cs_q <= '0;
              cb_q <= '0;
              corr_fe_q <= corr_fe_i;
              corr_dirty_q <= 1'b0;
            end else begin
              pc_q <= PcCorr;
              state_q <= StMicro;
            end
          end
        end
        StSave: begin
          tab_stiff_q <= rd_valid_q ? $signed(ram_rdata[191:128]) : fill_stiff_q;
          tab_beta_q <= rd_valid_q ? $signed(ram_rdata[127:64]) : fill_beta_q;
          tab_ack_q <= 1'b1;
          state_q <= StIdle;
        end
        StChk: begin
          inside_q <= in_window;
          if (!enable_q) state_q <= StFin;
          else if (need_refresh) state_q <= StRf1;
          else state_q <= StGate;
        end
        StRf1: if (u_done) begin
          inc_q <= inc_d;
          state_q <= StRf2;
        end
        StRf2: if (u_done) state_q <= StRf3;
        StRf3: if (u_done) begin
          period_q <= period_d;
          state_q <= StRf4;
        end
        StRf4: if (u_done) begin
          settle_prod_q <= u_p[31:0];
          cached_q <= 1'b1;
          cached_fe_q <= fe_q;
          state_q <= StGate;
        end
        StGate: begin
          if (frozen_q || !engaged_in_q || !inside_q) begin
            engaged_q <= '0;
            state_q <= StFin;
          end else begin
            if (engaged_q != 32'hffffffff) engaged_q <= engaged_q + 32'd1;
            if (since_q != 32'hffffffff) since_q <= since_q + 32'd1;
            phase_q <= phase_q + inc_q;
            if (settle_q != 32'd0) begin
              settle_q <= settle_q - 32'd1;
              state_q <= StFin;
            end else if (n_q == 32'd0 && periods_q == 32'd0) begin
              fe_start_q <= fe_q;
              period_n_q <= {16'd0, period_q};
              state_q <= StSample;
            end else if (df > cfg_quarter_bin_i || ndf > cfg_quarter_bin_i) begin
              state_q <= StFin;
            end else begin
              state_q <= StSample;
            end
          end
        end
        StSample: begin
          if (limited_in_q) limited_q <= limited_q + 32'd1;
          samples_q <= samples_q + 32'd1;
          state_q <= StSine;
        end
        StSine: if (sine_done) begin
          li_q <= 3'd0;
          state_q <= StLock;
        end
        StLock: if (u_done) begin
          case (li_q)
            3'd0: acc_q[0] <= add64(acc_q[0], x_acc);
            3'd1: acc_q[1] <= sub64(acc_q[1], x_acc);
            3'd2: acc_q[2] <= add64(acc_q[2], x_acc);
            3'd3: acc_q[3] <= sub64(acc_q[3], x_acc);
            default: power_q <= pow_tot[92] ? {92{1'b1}} : pow_tot[91:0];
          endcase
          li_q <= li_q + 3'd1;
          if (li_q == 3'd4) begin
            n_q <= n_q + 32'd1;
            state_q <= (n_q + 32'd1 < period_n_q) ? StFin : StPer1;
          end
        end
        StPer1: if (u_done) begin
          sq1_q <= x_sq;
          state_q <= StPer2;
        end
        StPer2: if (u_done) begin
          table_sq_q <= sq_tot[124] ? {124{1'b1}} : sq_tot[123:0];
          for (int k = 0; k < 4; k++) begin
            sum_q[k] <= add76(sum_q[k], {{12{acc_q[k][63]}}, acc_q[k]});
            acc_q[k] <= '0;
          end
          n_q <= '0;
          periods_q <= periods_q + 32'd1;
          if (block_n_q + 32'd1 == {16'd0, cfg_periods_i}) begin
            state_q <= StBlk;
          end else begin
            block_n_q <= block_n_q + 32'd1;
            state_q <= StFin;
          end
        end
        StBlk: begin
          block_n_q <= '0;
          blocks_q <= blocks_q + 32'd1;
          prev_power_q <= pv;
          state_q <= StGrow1;
        end
        StGrow1: if (u_done) begin
          glo_q <= u_p[77:0];
          state_q <= StGrow2;
        end
        StGrow2: if (u_done) begin
          power_q <= '0;
          if (growing) begin
            pc_q <= PcDamp;
            state_q <= StMicro;
          end else if ((blocks_q & (blocks_q - 32'd1)) == 32'd0) begin
            pc_q <= PcLook;
            state_q <= StMicro;
          end else begin
            state_q <= StFin;
          end
        end
        StMicro: begin
          pc_q <= pc_q + 8'd1;
          case (op)
            OpMul, OpMuli, OpRecip: begin
              pc_q <= pc_q;
              state_q <= StMwait;
            end
            OpSqwait: begin
              if (sq_busy) pc_q <= pc_q;
            end
            OpJmp: if (jump) pc_q <= ut;
            OpNormd, OpNorms0, OpNormc: begin
              nre_q <= nsel_re;
              nim_q <= nsel_im;
              ms_q <= '0;
              if (op == OpNormd) begin
                sat_q <= 1'b0;
                bad_q <= 1'b0;
                was_limited_q <= lim100 > {7'd0, samples_q};
                last_look_q <= {periods_q[30:0], 1'b0} > {16'd0, cfg_max_periods_i};
              end
              pc_q <= pc_q;
              state_q <= StMwait;
            end
            OpScale: begin
              // c = 0: by e0 - ed; c = 1: by em
              sat_q <= sat_q | sc_out[64];
            end
            OpLocate: begin
              i0_q <= lk;
              upper_q <= lw >= 64'sh0000_0800_0000_0000;  // 1/2 in Q20.44
            end
            OpRdbin: begin
              rd_valid_q <= valid_q[bin_addr];
              rd_dst_q <= ud;
              pc_q <= pc_q;
              state_q <= StMwait;
            end
            OpWrbin: begin
              valid_q[bin_addr] <= 1'b1;
              // At the pair's second write (c[0]: bin i0 + 1), so that its
              // read of bin i0 + 1 saw the fill as it was: the bin nearer fe.
              if (!uc[0]) begin
                pend_stiff_q <= opa;
                pend_beta_q <= opb;
              end else begin
                fill_stiff_q <= upper_q ? opa : pend_stiff_q;
                fill_beta_q <= upper_q ? opb : pend_beta_q;
              end
              corr_dirty_q <= 1'b1;
            end
            OpNeq: if (opa != opb) moved_q <= 1'b1;
            OpAct: begin
              case (uc)
                ACommit: begin
                  if (looks_q != 32'hffffffff) looks_q <= looks_q + 32'd1;
                end
                APrevset: begin
                  prev_none_q <= 1'b0;
                end
                AUpd: begin
                  if (updates_q != 32'hffffffff) updates_q <= updates_q + 32'd1;
                  updated_q <= 1'b1;
                  state_q <= StFin;
                end
                ARefl: begin
                  if (moved_q && reflexes_q != 32'hffffffff) reflexes_q <= reflexes_q + 32'd1;
                  updated_q <= moved_q;
                  state_q <= StFin;
                end
                AFalse: begin
                  updated_q <= 1'b0;
                  state_q <= StFin;
                end
                ACorr: begin
                  corr_dirty_q <= 1'b0;
                  state_q <= StIdle;
                end
                ALdfeCorr: begin
                  corr_fe_q <= corr_fe_i;
                end
                AMoved0: moved_q <= 1'b0;
                default: ;
              endcase
            end
            default: ;
          endcase
        end
        StMwait: begin
          case (op)
            OpMul, OpMuli, OpRecip: if (u_done) begin
              if (op == OpRecip) bad_q <= bad_q | u_bad;
              pc_q <= pc_q + 8'd1;
              state_q <= StMicro;
            end
            OpRdbin: begin
              pc_q <= pc_q + 8'd1;
              state_q <= StMicro;
            end
            default: begin  // the normalizes: the leading one, then the pair written
              if (ms_q == 2'd0) begin
                npos_q <= npos;
                nzero_q <= nzero;
                ms_q <= 2'd1;
              end else begin
                if (op == OpNormc) begin
                  magz_q <= nzero_q;
                  em_q <= nzero_q ? 8'sd0 : nexp;
                end else if (op == OpNorms0) begin
                  tmoves_q <= !nzero_q;
                  e0_q <= nzero_q ? 8'sd0 : nexp;
                end else begin
                  dzero_q <= nzero_q;
                  ed_q <= nzero_q ? 8'sd0 : nexp;
                end
                pc_q <= pc_q + 8'd1;
                state_q <= StMicro;
              end
            end
          endcase
        end
        StFin: begin
          step_clocks_q <= clocks_q;
          state_q <= StIdle;
        end
        default: state_q <= StIdle;
      endcase
      // The outputs' words, copied as the program writes them.
      if (w1_en) begin
        if (w1_a == RLere) lere_q <= w1_d;
        if (w1_a == RNoise) noise_q <= w1_d;
        if (w1_a == RCs) cs_q <= w1_d;
        if (w1_a == RCb) cb_q <= w1_d;
      end
      if (w2_en && w2_a == RLeim) leim_q <= w2_d;
      // TunerT::restart(settle): the lock-in from the start.
      if (rs_en) begin
        for (int k = 0; k < 4; k++) begin
          acc_q[k] <= '0;
          sum_q[k] <= '0;
        end
        table_sq_q <= '0;
        power_q <= '0;
        prev_power_q <= '0;
        limited_q <= '0;
        samples_q <= '0;
        n_q <= '0;
        periods_q <= '0;
        block_n_q <= '0;
        blocks_q <= '0;
        settle_q <= rs_settle;
        if (!rs_keep) since_q <= '0;
      end
    end
  end

  assign busy_o = state_q != StIdle;
  assign done_o = state_q == StFin;
  assign updated_o = updated_q;
  assign step_clocks_o = step_clocks_q;
  assign corr_valid_o = state_q == StIdle && !idle_corr;
  assign corr_stiff_o = cs_q;
  assign corr_beta_o = cb_q;
  assign tab_ack_o = tab_ack_q;
  assign tab_stiff_o = tab_stiff_q;
  assign tab_beta_o = tab_beta_q;
  assign bins_o = bins_q;
  assign frozen_o = frozen_q;
  assign updates_o = updates_q;
  assign reflexes_o = reflexes_q;
  assign looks_o = looks_q;
  assign last_error_re_o = lere_q;
  assign last_error_im_o = leim_q;
  assign last_noise_o = noise_q;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // Steps, control strobes and table accesses come while the block is idle.
  `ATMD_ASSERT(TunerStepWhenIdle, (step_i || configure_i || freeze_i || unfreeze_i ||
                                   reset_to_design_i || tab_we_i || tab_re_i) |-> !busy_o,
               clk_i, rst_ni)
  // The unit is started only when idle (its own assertion checks it too).
  `ATMD_ASSERT(TunerUnitIdleAtStart, u_start |-> !u_busy, clk_i, rst_ni)
  // A bin accessed by the program is within the table.
  // Two writes a clock only into different banks.
  `ATMD_ASSERT(TunerRfBanks, w1_en && w2_en |-> w1_a[0] != w2_a[0], clk_i, rst_ni)
  `ATMD_ASSERT(TunerBinInRange, (ram_re || ram_we) && state_q == StMicro |-> bin_addr < bins_q,
               clk_i, rst_ni)

endmodule

`default_nettype wire
