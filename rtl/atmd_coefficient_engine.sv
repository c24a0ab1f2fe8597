// SPDX-License-Identifier: Apache-2.0
// The coefficient engine: the slow path as a program on one multiplier,
// bit-exact to hls/coefficient_engine.hpp (which interprets the same ROM,
// generated into rtl/generated/atmd_coefficient_program.svh). A product
// takes MulClocks (7) on a 64 x 16 multiplier, a product by the constant one
// (exact) and every other instruction one clock, a reciprocal RecipClocks
// (48); a run takes at most the clocks tests/hls_coefficient_engine_test.cpp
// bounds, within the MaxCycles budget (CoefficientLatency periods of 750
// clocks) its result has to land in. cycles_o counts clocks
// (hls: EngineRun::cycles, engine_clocks()).
//
//   rom[pc] -> operand A, B (constants | inputs: fe, configuration | 80 scratch, Q20.44)
//   The ROM is read at the next pc: its operand fields as logic (they
//   address the operand RAMs in that clock), the rest from block RAM.
//   The scratch is RAM too: two copies (one per operand) of 80 x 64, read a
//   clock ahead at the next pc's operands like the input banks, a word
//   written in that clock forwarded. The results (scratch 0..15) are also
//   kept, in their output formats, in registers written with their words.
//   The configuration inputs come from the input banks: two copies (one per
//   operand) of two banks of 24 64-bit fields in RAM, read a clock ahead at
//   the next pc's operands. A configuration pass (atmd_config_store) writes
//   the staged bank word by word; cfg_swap_i, with a start, makes it the
//   bank in force.
//   A * B + bias (atmd_wide_unit's multiplier, signed, 128 b exact; 6 clocks,
//     the engine stalled): the bias rounds half up at the bit each result keeps
//   p1 = sat64(prod >>> 44)  (or p1 = the other operand, for a product by one)
//   base +- x (72 b, one carry-select adder: 40 b, and 32 b for either
//     carry): write p = neg ? sat(-p1) : p1 | acc op | store sat(acc +- p)
//   1/A (atmd_wide_unit's reciprocal over RecipClocks clocks, the engine
//   stalled; 64 b Q20.44), quantize A * B to Q2.38 or Q1.47,
//   compare A, B (two 32-bit compares) or a configuration bit -> pc
//   The tuner's correction (corr_stiff_i, corr_beta_i: operands
//   EngineCorrStiff, EngineCorrBeta, Q20.44 in gamma_n and beta_n units;
//   zero gives the design set) is taken with fe_i at a start, and again at
//   corr_we_i until the run has read it (the core's slew is computed after
//   the start), and read through the frequency's source, told apart by the
//   operand's low bits.
// start_i (re)starts a run with fe_i; the results hold until the next start
// (the output formats converted a clock after their words are written).
// Every instruction takes the clocks it took before (cycles_o is the HLS
// model's): the work is arranged within the clock, not spread over more.
`default_nettype none
`include "atmd_regmap_defines.svh"
`include "atmd_assert.svh"

module atmd_coefficient_engine (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      start_i,
  input  logic signed [39:0]        fe_i,       // Q8.32 Hz
  input  logic signed [63:0]        corr_stiff_i,  // tuner correction, Q20.44 [gamma_n units]
  input  logic signed [63:0]        corr_beta_i,   // tuner correction, Q20.44 [beta_n units]
  // The correction, taken again while a run has not read it yet (the core's
  // slew is computed after the run's start: its program reads the
  // correction only in the design gains, far into the run).
  input  logic                      corr_we_i,
  input  logic [`ATMD_CFG_BITS-1:0] cfg_i,      // configuration in force (its bits and theta0)
  input  logic                      cfg_we_i,   // a configuration word for the staged bank
  input  logic [6:0]                cfg_word_i,
  input  logic [31:0]               cfg_wdata_i,
  input  logic                      cfg_swap_i, // with start_i: the staged bank in force
  // The shared multiplier and reciprocal (atmd_wide_unit). hold_i: lent to
  // the period meter; the engine stands still (its clock count too), and
  // it is lent only between operations (op_wait_o low).
  input  logic                      hold_i,
  output logic                      op_wait_o,  // an operation started, not yet done
  // The instruction at pc reads the tuner's correction (a run; the core
  // holds it there, hold_i, until the correction is final).
  output logic                      corr_operand_o,
  output logic                      unit_start_o,
  output logic                      unit_recip_o,
  output logic signed [63:0]        unit_a_o,
  output logic signed [63:0]        unit_b_o,
  output logic signed [63:0]        unit_bias_o,
  output logic        [5:0]         unit_f_o,   // Q20.44: 44
  input  logic                      unit_done_i,
  input  logic              [127:0] unit_p_i,
  input  logic signed [63:0]        unit_y_i,
  input  logic                      unit_bad_i,
  output logic                      busy_o,
  output logic        [15:0]        cycles_o,   // clocks the last run took
  // Results, in the formats of the fast path and the trace
  output logic signed [39:0]        fe_o,       // Q8.32
  output logic signed [39:0]        b0_o,       // Q2.38
  output logic signed [39:0]        a1_o,
  output logic signed [39:0]        a2_o,
  output logic signed [47:0]        pole_o,     // Q1.47
  output logic signed [47:0]        gain_o,     // Q1.47
  output logic signed [47:0]        gp_o,       // Q8.40
  output logic signed [47:0]        gv_o,
  output logic signed [63:0]        gamma_o,    // Q20.44
  output logic signed [63:0]        alpha_o,
  output logic signed [63:0]        beta_o,
  output logic                      clamped_o,
  output logic                      feasible_o,
  output logic                      math_error_o
);

  `include "atmd_coefficient_program.svh"

  localparam int MaxCycles = atmd_pkg::EngineMaxCycles;
  localparam int RecipClocks = atmd_pkg::EngineRecipClocks;  // atmd_reciprocal, start to done
  localparam int MulClocks = atmd_pkg::EngineMulClocks;      // atmd_wide_mul: start, 4 limbs, sum, finish
  localparam int Scratch = atmd_pkg::EngineScratch;
  localparam logic [6:0] FirstInput = 7'(atmd_pkg::EngineFirstInput);
  localparam logic [6:0] FirstScratch = 7'(atmd_pkg::EngineFirstScratch);

  localparam logic signed [63:0] Max64 = {1'b0, {63{1'b1}}};
  localparam logic signed [63:0] Min64 = {1'b1, 63'd0};

  // Roundings and saturations at the widths they need. A product is rounded
  // half up at bit d by the multiplier's bias 2^(d-1) (p >>> d is then the
  // rounded value, no adder); saturating an m-bit value to n bits is a check
  // that bits m-1 .. n-1 agree. The same results as the HLS AP_RND, AP_SAT
  // assignments, without the 128-bit adders and comparators the plain
  // expressions would build.
  function automatic logic signed [63:0] neg_sat64(input logic signed [63:0] x);
    neg_sat64 = (x == Min64) ? Max64 : -x;
  endfunction

  logic                 running_q;
  logic [8:0]           pc_q;
  logic [15:0]          cycle_q, cycles_q;
  logic signed [71:0]   acc_q;
  logic signed [39:0]   fe_q;
  logic signed [63:0]   corr_stiff_q, corr_beta_q;
  logic                 bad_q;
  logic                 wait_q;  // a product or reciprocal in flight: started, not done

  // Decode
  logic [37:0] instr;           // the instruction at pc_q, fetched a clock ahead
  logic [23:0] control_q;       // its {target, dst, neg, mode, op} (block RAM)
  logic [13:0] operands_q;      // its {b, a}
  logic [3:0]  op;
  logic [2:0]  mode;
  logic        neg;
  logic [6:0]  dst;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [6:0]  ia, ib;  // the high bits decoded ahead (src_a_q, src_b_q); the assertions read them
  /* verilator lint_on UNUSEDSIGNAL */
  logic [8:0]  target;
  assign instr  = {control_q[23:15], operands_q, control_q[14:0]};
  assign op     = instr[3:0];
  assign mode   = instr[6:4];
  assign neg    = instr[7];
  assign dst    = instr[14:8];
  assign ia     = instr[21:15];
  assign ib     = instr[28:22];
  assign target = instr[37:29];

  // An operand field's decode, {the constant one, source}: chosen ahead
  // with the fields and registered (src_a_q, src_b_q), so an operand is a
  // mux of its sources behind flops only.
  localparam logic [1:0] SrcConst = 2'd0, SrcFe = 2'd1, SrcCfg = 2'd2, SrcScratch = 2'd3;
  function automatic logic [2:0] src_decode(input logic [6:0] k);
    src_decode[2] = k == atmd_pkg::EngineConstOne;
    if (k < FirstInput) src_decode[1:0] = SrcConst;
    else if (k == FirstInput || k == 7'(atmd_pkg::EngineCorrStiff) ||
             k == 7'(atmd_pkg::EngineCorrBeta))
      src_decode[1:0] = SrcFe;  // the ports: fe and the tuner's correction
    else if (k < FirstScratch) src_decode[1:0] = SrcCfg;
    else src_decode[1:0] = SrcScratch;
  endfunction
  function automatic logic signed [63:0] operand(input logic [1:0] src, input logic [3:0] k,
                                                 input logic [63:0] scratch,
                                                 input logic [63:0] cfg, input logic [39:0] fe,
                                                 input logic [63:0] cs, input logic [63:0] cb);
    case (src)
      SrcConst: operand = engine_constant(k);
      SrcFe:
        if (k == 4'(atmd_pkg::EngineCorrStiff)) operand = cs;
        else if (k == 4'(atmd_pkg::EngineCorrBeta)) operand = cb;
        else operand = {{12{fe[39]}}, fe, 12'd0};  // Q8.32 -> Q20.44, exact
      SrcCfg: operand = cfg;
      default: operand = scratch;
    endcase
  endfunction

  // ---------------------------------------------------------------------------
  // Input banks: the configuration fields the program reads, in RAM
  // ---------------------------------------------------------------------------
  // The next pc (what pc_q becomes at this edge): the ROM and the banks are
  // read a clock ahead, for the instruction it holds and its operands; while
  // an instruction stalls the same word and fields are read again. A
  // branch's decision (a 64-bit compare) comes late in the clock, so the
  // operand fields of each possible next pc are looked up and decoded (bank
  // slots, scratch addresses, forwarding compares) beside it and only
  // chosen by it.
  logic [8:0]  pc_n, pc_inc;
  logic        take, advance;
  logic        bank_q, bank_rd;
  logic [13:0] operands_n;  // the next instruction's {b, a}
  logic [4:0]  ia_n, ib_n;  // the next instruction's operands as bank slots
  logic [6:0]  wslot;
  logic [5:0]  raddr_a, raddr_b, waddr;
  logic        in_we_lo, in_we_hi;
  logic [31:0] a_lo, a_hi, b_lo, b_hi;
  // The candidates for the next instruction's fields: pc 0 (a start), pc +
  // 1, the target (a branch taken), pc_q's (no advance); nsel picks one.
  localparam logic [1:0] NextZero = 2'd0, NextInc = 2'd1, NextTarget = 2'd2, NextSame = 2'd3;
  localparam logic [13:0] Ops0 = engine_rom_operands(9'd0);
  // (Flat vectors, candidate i at [i * w +: w]: Yosys 0.23 takes no packed arrays.)
  logic [1:0]  nsel;
  logic [55:0] c_ops;             // {b, a}
  logic [19:0] c_ia, c_ib;        // bank slots (index - 17)
  logic [27:0] c_ra, c_rb;        // scratch addresses (index - 48)
  logic [3:0]  c_fwd_a, c_fwd_b;  // the word being written (scr_waddr) read
  logic [11:0] c_src_a, c_src_b;  // src_decode
  logic [2:0]  src_a_q, src_b_q;
  logic [6:0]  scr_waddr;
  assign advance = running_q && !cut && !stall && !hold_i;
  assign pc_inc = pc_q + 9'd1;
  always_comb begin
    c_ops[NextZero * 14 +: 14] = Ops0;
    c_ops[NextInc * 14 +: 14] = engine_rom_operands(pc_inc);
    c_ops[NextTarget * 14 +: 14] = engine_rom_operands(target);
    c_ops[NextSame * 14 +: 14] = operands_q;
    for (int i = 0; i < 4; i++) begin
      c_ia[i * 5 +: 5] = 5'(c_ops[i * 14 +: 7] - (FirstInput + 7'd1));
      c_ib[i * 5 +: 5] = 5'(c_ops[i * 14 + 7 +: 7] - (FirstInput + 7'd1));
      c_ra[i * 7 +: 7] = c_ops[i * 14 +: 7] - FirstScratch;
      c_rb[i * 7 +: 7] = c_ops[i * 14 + 7 +: 7] - FirstScratch;
      c_fwd_a[i] = scr_waddr == c_ra[i * 7 +: 7];
      c_fwd_b[i] = scr_waddr == c_rb[i * 7 +: 7];
      c_src_a[i * 3 +: 3] = src_decode(c_ops[i * 14 +: 7]);
      c_src_b[i * 3 +: 3] = src_decode(c_ops[i * 14 + 7 +: 7]);
    end
    if (start_i) nsel = NextZero;
    else if (advance) nsel = take ? NextTarget : NextInc;
    else nsel = NextSame;
    if (start_i) pc_n = '0;
    else if (advance) pc_n = take ? target : pc_inc;
    else pc_n = pc_q;
    operands_n = c_ops[nsel * 14 +: 14];
    ia_n = c_ia[nsel * 5 +: 5];
    ib_n = c_ib[nsel * 5 +: 5];
    // A swap comes with a start: the first instruction already reads the new bank.
    bank_rd = cfg_swap_i ? !bank_q : bank_q;
    raddr_a = {bank_rd, ia_n};
    raddr_b = {bank_rd, ib_n};
    // Writes go to the staged bank.
    wslot = engine_word_slot(cfg_word_i);
    waddr = {!bank_q, wslot[4:0]};
    in_we_lo = cfg_we_i && wslot[6] && !wslot[5];
    in_we_hi = cfg_we_i && wslot[6] && wslot[5];
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) bank_q <= 1'b0;
    else if (cfg_swap_i) bank_q <= !bank_q;
  end
  // The ROM's registered reads: the instruction pc_q holds (pc_q is pc_n's
  // register; operands_q reset with it, as the fields at pc 0).
  always_ff @(posedge clk_i) begin
    control_q <= engine_rom_control[pc_n];
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      operands_q <= Ops0;
      src_a_q <= src_decode(Ops0[6:0]);
      src_b_q <= src_decode(Ops0[13:7]);
    end else begin
      operands_q <= operands_n;
      src_a_q <= c_src_a[nsel * 3 +: 3];
      src_b_q <= c_src_b[nsel * 3 +: 3];
    end
  end
  // One copy per operand (a product may take both from the configuration).
  atmd_ram_1r1w #(.Words(64), .Width(32)) u_in_a_lo (
    .clk_i, .we_i(in_we_lo), .waddr_i(waddr), .wdata_i(cfg_wdata_i), .re_i(1'b1),
    .raddr_i(raddr_a), .rdata_o(a_lo)
  );
  atmd_ram_1r1w #(.Words(64), .Width(32)) u_in_a_hi (
    .clk_i, .we_i(in_we_hi), .waddr_i(waddr), .wdata_i(cfg_wdata_i), .re_i(1'b1),
    .raddr_i(raddr_a), .rdata_o(a_hi)
  );
  atmd_ram_1r1w #(.Words(64), .Width(32)) u_in_b_lo (
    .clk_i, .we_i(in_we_lo), .waddr_i(waddr), .wdata_i(cfg_wdata_i), .re_i(1'b1),
    .raddr_i(raddr_b), .rdata_o(b_lo)
  );
  atmd_ram_1r1w #(.Words(64), .Width(32)) u_in_b_hi (
    .clk_i, .we_i(in_we_hi), .waddr_i(waddr), .wdata_i(cfg_wdata_i), .re_i(1'b1),
    .raddr_i(raddr_b), .rdata_o(b_hi)
  );

  // ---------------------------------------------------------------------------
  // Scratch: 80 words in RAM, one copy per operand, read ahead as the banks
  // ---------------------------------------------------------------------------
  // A word is written when its instruction retires (scr_we); the next
  // instruction's operands are read in that same clock, so a read of the
  // word being written takes the written value instead (the RAM would give
  // the old one).
  logic        scr_we, fwd_a_q, fwd_b_q;
  logic [6:0]  ra_n, rb_n;
  logic [63:0] wdata, fwd_q, scr_a, scr_b;
  assign scr_waddr = dst - FirstScratch;
  assign ra_n = c_ra[nsel * 7 +: 7];
  assign rb_n = c_rb[nsel * 7 +: 7];
  atmd_ram_1r1w #(.Words(Scratch), .Width(64)) u_scratch_a (
    .clk_i, .we_i(scr_we), .waddr_i(scr_waddr), .wdata_i(wdata), .re_i(1'b1),
    .raddr_i(ra_n), .rdata_o(scr_a)
  );
  atmd_ram_1r1w #(.Words(Scratch), .Width(64)) u_scratch_b (
    .clk_i, .we_i(scr_we), .waddr_i(scr_waddr), .wdata_i(wdata), .re_i(1'b1),
    .raddr_i(rb_n), .rdata_o(scr_b)
  );
  always_ff @(posedge clk_i) begin
    fwd_a_q <= scr_we && c_fwd_a[nsel];
    fwd_b_q <= scr_we && c_fwd_b[nsel];
    fwd_q <= wdata;
  end

  logic signed [63:0] a, b;
  logic               a_min, b_min;  // a == Min64, b == Min64: from each source, beside the mux
  assign a = operand(src_a_q[1:0], ia[3:0], fwd_a_q ? fwd_q : scr_a, {a_hi, a_lo}, fe_q,
                     corr_stiff_q, corr_beta_q);
  assign b = operand(src_b_q[1:0], ib[3:0], fwd_b_q ? fwd_q : scr_b, {b_hi, b_lo}, fe_q,
                     corr_stiff_q, corr_beta_q);
  // The constants that are Min64 (none in the generated table; a mask
  // fixed at elaboration, not a compare on the table's output). The
  // frequency never is: its bits 63 and 62 are both its sign. Nor is the
  // tuner's correction taken as Min64: the program never negates it
  // (tests/hls_coefficient_engine_test.cpp) and the tuner bounds it far
  // below (hls/tuner.hpp: tuner_max_rel k2).
  localparam logic [15:0] ConstMin = {
      engine_constant(4'd15) == Min64, engine_constant(4'd14) == Min64,
      engine_constant(4'd13) == Min64, engine_constant(4'd12) == Min64,
      engine_constant(4'd11) == Min64, engine_constant(4'd10) == Min64,
      engine_constant(4'd9) == Min64, engine_constant(4'd8) == Min64,
      engine_constant(4'd7) == Min64, engine_constant(4'd6) == Min64,
      engine_constant(4'd5) == Min64, engine_constant(4'd4) == Min64,
      engine_constant(4'd3) == Min64, engine_constant(4'd2) == Min64,
      engine_constant(4'd1) == Min64, engine_constant(4'd0) == Min64};
  // (And-or, not a mux: Yosys would share one compare behind a mux.)
  function automatic logic operand_min(input logic [1:0] src, input logic [3:0] k,
                                       input logic [15:0] cmin, input logic fwd,
                                       input logic [63:0] fwd_word,
                                       input logic [63:0] scratch, input logic [63:0] cfg);
    operand_min = (src == SrcConst && cmin[k]) || (src == SrcCfg && cfg == Min64) ||
                  (src == SrcScratch && fwd && fwd_word == Min64) ||
                  (src == SrcScratch && !fwd && scratch == Min64);
  endfunction
  assign a_min = operand_min(src_a_q[1:0], ia[3:0], ConstMin, fwd_a_q, fwd_q, scr_a,
                             {a_hi, a_lo});
  assign b_min = operand_min(src_b_q[1:0], ib[3:0], ConstMin, fwd_b_q, fwd_q, scr_b,
                             {b_hi, b_lo});

  // Datapath
  logic signed [63:0]  p1, addend, recip_x, recip_y, recip_w, qcoef, qpole;
  logic signed [71:0]  base, res, acc_d;
  logic signed [63:0]  store;
  logic signed [71:0]  opd;
  /* verilator lint_off UNUSEDSIGNAL */
  logic        [41:0]  sum_lo;   // {carry out, 40 b, carry in's bit}
  logic        [32:0]  sum_hi1;  // {32 b, carry in's bit}
  /* verilator lint_on UNUSEDSIGNAL */
  logic        [31:0]  sum_hi0;
  logic                p_ovf, p1_min, ok_hi0, ok_hi1, store_ok;
  logic                write, sub, by_one, is_product;
  logic                recip_bad, recip_neg;

  // The reciprocal's input apart from the block that uses its output.
  always_comb begin
    recip_neg = (op == atmd_pkg::EngineOpRecipSigned) && a[63];
    recip_x = recip_neg ? neg_sat64(a) : a;
  end

  // A product by the constant one is the other operand (S(x 1) = x): one
  // clock. Every other product, and every quantization, runs on the
  // multiplier.
  assign by_one = src_a_q[2] || src_b_q[2];
  assign is_product = (op == atmd_pkg::EngineOpMul && !by_one) || op == atmd_pkg::EngineOpQuant;

  // Reciprocals and products: started at the instruction's first clock, the
  // engine stalled until their done (wait_q: started, not yet done). The
  // unit's done belongs to the operation started last, which while the
  // engine waits is its own (the unit is lent only between operations).
  logic is_recip, rec_start, rec_done, mul_start, mul_done, stall, cut;
  logic [15:0] cost;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [127:0] mul_p;  // the bits below the lowest rounding (bit 41) are not needed
  /* verilator lint_on UNUSEDSIGNAL */
  assign is_recip = op == atmd_pkg::EngineOpRecip || op == atmd_pkg::EngineOpRecipSigned;
  assign rec_start = running_q && is_recip && !wait_q && !start_i && !cut && !hold_i;
  assign mul_start = running_q && is_product && !wait_q && !start_i && !cut && !hold_i;
  assign rec_done = unit_done_i && wait_q;
  assign mul_done = unit_done_i && wait_q;
  assign recip_y = unit_y_i;
  assign recip_bad = unit_bad_i;
  assign mul_p = unit_p_i;
  assign stall = (is_recip && !rec_done) || (is_product && !mul_done);

  // The product A * B + bias, exact (|A B| <= 2^126). The bias rounds half up
  // where the result is taken: 2^43 for Q20.44 (bits 44 up), 2^49 for the
  // low-pass coefficient's Q2.38 (bits 50 up), 2^40 for the pole's first
  // rounding to Q8.40 (bits 41 up). A reciprocal (of recip_x, Q20.44) runs
  // its own products, unbiased.
  always_comb begin
    if (op == atmd_pkg::EngineOpQuant) unit_bias_o = (mode == 3'd0) ? 64'sd1 <<< 49 : 64'sd1 <<< 40;
    else unit_bias_o = 64'sd1 <<< 43;
    unit_a_o = is_recip ? recip_x : a;
    unit_b_o = b;
  end
  assign unit_start_o = mul_start || rec_start;
  assign unit_recip_o = is_recip;
  assign unit_f_o = 6'd44;
  assign op_wait_o = wait_q;

  // The rounded products (bits below each rounding are not needed).
  /* verilator lint_off UNUSEDSIGNAL */
  logic signed [83:0] r44;
  logic signed [77:0] r50;
  logic signed [86:0] r41;
  logic signed [46:0] t3;
  logic signed [39:0] q40;
  logic signed [47:0] q48;
  /* verilator lint_on UNUSEDSIGNAL */
  always_comb begin
    r44 = $signed(mul_p[127:44]);
    r50 = $signed(mul_p[127:50]);
    r41 = $signed(mul_p[127:41]);
    // Q20.44, saturated; a product by one is exact. p1_min: p1 == Min64,
    // found beside p1 (not by a compare behind it).
    p_ovf = !(&r44[83:63] || !(|r44[83:63]));
    if (by_one) begin
      p1 = src_a_q[2] ? b : a;
      p1_min = src_a_q[2] ? b_min : a_min;
    end else begin
      p1 = !p_ovf ? r44[63:0] : (r44[83] ? Min64 : Max64);
      p1_min = r44[83] && (p_ovf || !(|r44[62:0]));
    end
    // Quantize the exact product: Q2.38, back into Q20.44 exactly; Q1.47 by
    // way of Q8.40 as the HLS model (then 3 more bits rounded half up), back
    // into Q20.44 rounded half up.
    q40 = (&r50[77:39] || !(|r50[77:39])) ? r50[39:0] : {r50[77], {39{!r50[77]}}};
    qcoef = {{18{q40[39]}}, q40, 6'd0};
    q48 = (&r41[86:47] || !(|r41[86:47])) ? r41[47:0] : {r41[86], {47{!r41[86]}}};
    t3 = {q48[47], q48[47:2]} + 47'sd1;
    qpole = {{18{t3[46]}}, t3[46:1]};
    recip_w = recip_neg ? -recip_y : recip_y;

    // One adder for every mode: res = base + p or base - p, p = neg ?
    // sat(-p1) : p1. Negating p folds into the add's sign; sat(-Min) = Max
    // is -(Min + 1), so the addend is p1 with Min replaced by Min + 1 when
    // negated (bit 0 set).
    addend = {p1[63:1], p1[0] | (neg && p1_min)};
    base = (mode == atmd_pkg::EngineModeWrite || mode == atmd_pkg::EngineModeLoad ||
            mode == atmd_pkg::EngineModeLoadNeg) ? 72'sd0 : acc_q;
    sub = neg ^ (mode == atmd_pkg::EngineModeLoadNeg || mode == atmd_pkg::EngineModeSub ||
                 mode == atmd_pkg::EngineModeStoreSub);
    // res = base + (sub ? ~addend : addend) + sub, carry-select: the low 40
    // bits (carry in at bit 0: {x, 1} + {y, c} is x + y + c, shifted), the
    // high 32 for either carry out of them, chosen by it; the saturation
    // check of each high half beside the low chain.
    opd = {{8{addend[63]}}, addend} ^ {72{sub}};
    sum_lo = {1'b0, base[39:0], 1'b1} + {1'b0, opd[39:0], sub};
    sum_hi0 = base[71:40] + opd[71:40];
    sum_hi1 = {base[71:40], 1'b1} + {opd[71:40], 1'b1};
    ok_hi0 = &sum_hi0[31:23] || !(|sum_hi0[31:23]);
    ok_hi1 = &sum_hi1[32:24] || !(|sum_hi1[32:24]);
    if (sum_lo[41]) begin
      res = {sum_hi1[32:1], sum_lo[40:1]};
      store_ok = ok_hi1;
    end else begin
      res = {sum_hi0, sum_lo[40:1]};
      store_ok = ok_hi0;
    end
    store = store_ok ? res[63:0] : (res[71] ? Min64 : Max64);

    acc_d = acc_q;
    wdata = res[63:0];
    write = 1'b0;
    case (op)
      atmd_pkg::EngineOpMul: begin
        case (mode)
          atmd_pkg::EngineModeWrite: write = 1'b1;
          atmd_pkg::EngineModeLoad, atmd_pkg::EngineModeLoadNeg, atmd_pkg::EngineModeAdd,
          atmd_pkg::EngineModeSub: acc_d = res;
          default: begin  // store-add, store-sub
            wdata = store;
            acc_d = {{8{store[63]}}, store};
            write = 1'b1;
          end
        endcase
      end
      atmd_pkg::EngineOpRecip, atmd_pkg::EngineOpRecipSigned: begin
        wdata = recip_w;
        write = 1'b1;
      end
      atmd_pkg::EngineOpQuant: begin
        wdata = (mode == 3'd0) ? qcoef : qpole;
        write = 1'b1;
      end
      default: ;
    endcase
  end

  // a > b as two 32-bit compares side by side (the high halves signed, the
  // low unsigned), not one 64-bit chain.
  logic a_gt_b;
  assign a_gt_b = ($signed(a[63:32]) > $signed(b[63:32])) ||
                  (a[63:32] == b[63:32] && a[31:0] > b[31:0]);
  always_comb begin
    case (op)
      atmd_pkg::EngineOpBranchGt: take = a_gt_b;
      atmd_pkg::EngineOpBranchLe: take = !a_gt_b;
      atmd_pkg::EngineOpBranchCfg: take = engine_cfg_bit(ia[1:0], cfg_i) != neg;
      atmd_pkg::EngineOpJump: take = 1'b1;
      default: take = 1'b0;
    endcase
  end

  // A run is cut before an instruction that would pass MaxCycles clocks
  // (hls: the same rule), so the budget holds on any path.
  assign cost = is_recip ? RecipClocks[15:0] : is_product ? MulClocks[15:0] : 16'd1;
  assign cut = !wait_q && ({16'd0, cycle_q} + {16'd0, cost} > MaxCycles);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      running_q <= 1'b0;
      pc_q <= '0;
      cycle_q <= '0;
      cycles_q <= '0;
      acc_q <= '0;
      fe_q <= '0;
      bad_q <= 1'b0;
      wait_q <= 1'b0;
    end else if (start_i) begin
      wait_q <= 1'b0;
      running_q <= 1'b1;
      pc_q <= '0;
      cycle_q <= '0;
      acc_q <= '0;
      fe_q <= fe_i;
      bad_q <= 1'b0;
    end else if (hold_i) begin
      // lent to the meter: everything stands still
    end else if (running_q && cut) begin
      running_q <= 1'b0;
      cycles_q <= cycle_q;
      bad_q <= 1'b1;  // out of clocks before the program's end: the set is flagged
    end else if (running_q && stall) begin
      wait_q <= 1'b1;
      cycle_q <= cycle_q + 16'd1;
    end else if (running_q) begin
      wait_q <= 1'b0;
      acc_q <= acc_d;
      pc_q <= pc_n;
      cycle_q <= cycle_q + 16'd1;
      if (is_recip && recip_bad) bad_q <= 1'b1;
      if (op == atmd_pkg::EngineOpHalt) begin
        running_q <= 1'b0;
        cycles_q <= cycle_q + 16'd1;
      end
    end
  end

  // The correction: at a start, or written again before the run reads it
  // (corr_read_q: an instruction with a correction operand has run).
  /* verilator lint_off UNUSEDSIGNAL */
  logic corr_read_q;  // read by EngineCorrBeforeRead
  /* verilator lint_on UNUSEDSIGNAL */
  logic corr_operand;
  assign corr_operand = (src_a_q[1:0] == SrcFe &&
                         (ia[3:0] == 4'(atmd_pkg::EngineCorrStiff) ||
                          ia[3:0] == 4'(atmd_pkg::EngineCorrBeta))) ||
                        (src_b_q[1:0] == SrcFe &&
                         (ib[3:0] == 4'(atmd_pkg::EngineCorrStiff) ||
                          ib[3:0] == 4'(atmd_pkg::EngineCorrBeta)));
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      corr_stiff_q <= '0;
      corr_beta_q <= '0;
      corr_read_q <= 1'b0;
    end else begin
      if (start_i || corr_we_i) begin
        corr_stiff_q <= corr_stiff_i;
        corr_beta_q <= corr_beta_i;
      end
      if (start_i) corr_read_q <= 1'b0;
      else if (running_q && !hold_i && corr_operand) corr_read_q <= 1'b1;
    end
  end
  assign corr_operand_o = running_q && corr_operand;
  // A late correction reaches the run before it is read.
  `ATMD_ASSERT(EngineCorrBeforeRead, (corr_we_i && !start_i && running_q) |-> !corr_read_q,
               clk_i, rst_ni)

  // Scratch words are not reset: the program writes each before reading it
  // (tests/hls_coefficient_engine_test.cpp checks this on every run).
  assign scr_we = running_q && !start_i && !hold_i && !cut && !stall && write &&
                  op != atmd_pkg::EngineOpHalt;

  // Results: scratch 0..15 hold them (hls: engine::kOut*).
  // The bits below each rounding's half are not needed (lint waived).
  /* verilator lint_off UNUSEDSIGNAL */
  function automatic logic signed [39:0] to_q2_38(input logic [63:0] x);
    logic signed [59:0] t;
    t = $signed({x[63], x[63:5]}) + 60'sd1;
    to_q2_38 = (&t[59:40] || !(|t[59:40])) ? t[40:1] : {t[59], {39{!t[59]}}};
  endfunction
  function automatic logic signed [47:0] to_q8_40(input logic [63:0] x);
    logic signed [61:0] t;
    t = $signed({x[63], x[63:3]}) + 62'sd1;
    to_q8_40 = (&t[61:48] || !(|t[61:48])) ? t[48:1] : {t[61], {47{!t[61]}}};
  endfunction
  /* verilator lint_on UNUSEDSIGNAL */
  // Q20.44 -> Q1.47: three more fraction bits, exact; saturated.
  function automatic logic signed [47:0] to_q1_47(input logic [63:0] x);
    to_q1_47 = (&x[63:44] || !(|x[63:44])) ? {x[44:0], 3'd0} : {x[63], {47{!x[63]}}};
  endfunction

  assign busy_o       = running_q;
  assign cycles_o     = cycles_q;
  assign fe_o         = fe_q;
  // The results, converted a clock after their words are written (from
  // fwd_q, the word written: its rounding adder not behind the engine's).
  // A result's last write is the run's, and the run's halt at least a clock
  // after it, so they are in place when busy_o falls; like the scratch,
  // they hold until overwritten.
  logic signed [39:0] b0_q, a1_q, a2_q;
  logic signed [47:0] pole_q, gp_q, gv_q;
  logic signed [63:0] gamma_q, alpha_q, beta_q;
  logic               clamped_q, feasible_q;
  logic               out_we_q;
  logic        [6:0]  out_addr_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) out_we_q <= 1'b0;
    else out_we_q <= scr_we;
  end
  always_ff @(posedge clk_i) begin
    out_addr_q <= scr_waddr;
    if (out_we_q) begin
      unique case (out_addr_q)
        7'(atmd_pkg::EngineOutB0): b0_q <= to_q2_38(fwd_q);
        7'(atmd_pkg::EngineOutA1): a1_q <= to_q2_38(fwd_q);
        7'(atmd_pkg::EngineOutA2): a2_q <= to_q2_38(fwd_q);
        7'(atmd_pkg::EngineOutPole): pole_q <= to_q1_47(fwd_q);
        7'(atmd_pkg::EngineOutGamma): gamma_q <= fwd_q;
        7'(atmd_pkg::EngineOutAlpha): alpha_q <= fwd_q;
        7'(atmd_pkg::EngineOutBeta): beta_q <= fwd_q;
        7'(atmd_pkg::EngineOutClamped): clamped_q <= $signed(fwd_q) > 64'sd0;
        7'(atmd_pkg::EngineOutFeasible): feasible_q <= $signed(fwd_q) > 64'sd0;
        7'(atmd_pkg::EngineOutGp): gp_q <= to_q8_40(fwd_q);
        7'(atmd_pkg::EngineOutGv): gv_q <= to_q8_40(fwd_q);
        default: ;
      endcase
    end
  end
  assign b0_o         = b0_q;
  assign a1_o         = a1_q;
  assign a2_o         = a2_q;
  assign pole_o       = pole_q;
  assign gain_o       = to_q1_47(cfg_i[atmd_pkg::CfgTheta0Lsb +: 64]);
  assign gamma_o      = gamma_q;
  assign alpha_o      = alpha_q;
  assign beta_o       = beta_q;
  assign clamped_o    = clamped_q;
  assign feasible_o   = feasible_q;
  assign gp_o         = gp_q;
  assign gv_o         = gv_q;
  assign math_error_o = bad_q;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // The 9-bit pc addresses the whole program; the 7-bit operand index every scratch word.
  `ATMD_ASSERT_INIT(EngineRomFitsPc, EngineProgramSize <= 512)
  `ATMD_ASSERT_INIT(EngineScratchFitsIndex, atmd_pkg::EngineFirstScratch + Scratch <= 128)
  // A running pc past the program's end would execute the ROM's default word, not the program.
  `ATMD_ASSERT(EnginePcInProgram, running_q |-> pc_q < 9'(EngineProgramSize), clk_i, rst_ni)
  // A write to an index outside the 80 scratch words would be lost (or alias another word).
  `ATMD_ASSERT(EngineWriteToScratch, (running_q && write) |-> (7'(dst - FirstScratch) < 7'(Scratch)),
               clk_i, rst_ni)
  // The MaxCycles budget (CoefficientLatency periods of 750 clocks) is what lets a set land in time.
  `ATMD_ASSERT(EngineCyclesInBudget, cycle_q <= 16'(MaxCycles) && cycles_q <= 16'(MaxCycles),
               clk_i, rst_ni)
  // The shared unit: an operation started only when none is in flight, and
  // never while it is lent; the engine is lent only between operations.
  `ATMD_ASSERT(EngineUnitStartIdle, unit_start_o |-> !wait_q, clk_i, rst_ni)
  `ATMD_ASSERT(EngineUnitNotWhileHeld, unit_start_o |-> !hold_i, clk_i, rst_ni)
  `ATMD_ASSERT(EngineHeldBetweenOps, hold_i |-> (!wait_q || start_i), clk_i, rst_ni)
  // The banks: a swap only with a start (a run reads one bank throughout),
  // and never in the clock of a staged write (it would land in the bank in force).
  `ATMD_ASSERT(EngineSwapWithStart, cfg_swap_i |-> start_i, clk_i, rst_ni)
  `ATMD_ASSERT(EngineNoWriteAtSwap, !(cfg_swap_i && cfg_we_i), clk_i, rst_ni)
  // The bank read ahead is the pc's: the operands read are the instruction's.
  `ATMD_ASSERT(EnginePcFollowsPrefetch, running_q |-> pc_q == $past(pc_n), clk_i, rst_ni)
  // The results are in place when the run ends (their conversion a clock
  // after the write): no write in the run's last clock.
  `ATMD_ASSERT(EngineNoWriteAtEnd, (scr_we |=> busy_o), clk_i, rst_ni)
`ifdef ATMD_ASSERT_ON
  // The operand fields chosen ahead (nsel) are the ROM's at the pc.
  logic [13:0] asrt_ops;
  assign asrt_ops = engine_rom_operands(pc_q);
  `ATMD_ASSERT(EngineOperandsAtPc, operands_q == asrt_ops, clk_i, rst_ni)
  // A reference model of the scratch, written as the RAM is: every scratch
  // operand an instruction uses (read a clock ahead, forwarded or not) is
  // the word the program last wrote there.
  logic [63:0] asrt_mem_q [Scratch];
  logic [63:0] asrt_a, asrt_b;
  always_ff @(posedge clk_i) begin
    if (scr_we) asrt_mem_q[scr_waddr] <= wdata;
  end
  assign asrt_a = asrt_mem_q[ia - FirstScratch];  // (Verilator 5.006: no array select in a property)
  assign asrt_b = asrt_mem_q[ib - FirstScratch];
  `ATMD_ASSERT(EngineScratchReadA, (running_q && ia >= FirstScratch) |-> a == asrt_a, clk_i, rst_ni)
  `ATMD_ASSERT(EngineScratchReadB, (running_q && ib >= FirstScratch) |-> b == asrt_b, clk_i, rst_ni)
  // A scratch word is written only when its instruction retires: never on a
  // stall (product or reciprocal in flight), a cut (budget spent), a restart or idle.
  `ATMD_ASSERT(EngineWriteOnRetire, scr_we |-> (running_q && !start_i && !hold_i && !cut && !stall),
               clk_i, rst_ni)
`endif

endmodule

`default_nettype wire
