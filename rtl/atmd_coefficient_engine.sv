// The coefficient engine: the slow path as a program on one multiplier,
// bit-exact to hls/coefficient_engine.hpp (which interprets the same ROM,
// generated into rtl/generated/atmd_coefficient_program.svh). One
// instruction per clock, a reciprocal RecipClocks (48); a run takes at most
// the clocks tests/hls_coefficient_engine_test.cpp bounds, within the
// 3000-clock budget of the four periods its result has to land in.
// cycles_o counts instructions (hls: EngineRun::cycles).
//
//   rom[pc] -> operand A, B (constants | inputs: fe, configuration | 80 scratch, Q20.44)
//   A * B (128 b exact) -> round half up at 2^-44, saturate to 64 b = p1
//   p = neg ? sat(-p1) : p1 -> write | acc (72 b, exact) op | store sat(acc +- p)
//   1/A (atmd_reciprocal over RecipClocks clocks, the engine stalled; 64 b
//   Q20.44), quantize A * B to Q2.38 or Q1.47,
//   compare A, B or a configuration bit -> pc
// start_i (re)starts a run with fe_i; the results hold until the next start.
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_coefficient_engine (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic                      start_i,
  input  logic signed [39:0]        fe_i,       // Q8.32 Hz
  input  logic [`ATMD_CFG_BITS-1:0] cfg_i,      // configuration in force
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
  localparam int Scratch = atmd_pkg::EngineScratch;
  localparam logic [6:0] FirstInput = 7'(atmd_pkg::EngineFirstInput);
  localparam logic [6:0] FirstScratch = 7'(atmd_pkg::EngineFirstScratch);

  localparam logic signed [63:0] Max64 = {1'b0, {63{1'b1}}};
  localparam logic signed [63:0] Min64 = {1'b1, 63'd0};

  // Roundings and saturations at the widths they need. Round half up at bit
  // d of x is ((x >>> (d - 1)) + 1) >>> 1 (adding 2^(d-1) carries only into
  // the bits at and above d - 1), so each adder spans the bits it keeps;
  // saturating an m-bit value to n bits is a check that bits m-1 .. n-1
  // agree. The same results as the HLS AP_RND, AP_SAT assignments, without
  // the 128-bit adders and comparators the plain expressions would build.
  function automatic logic signed [63:0] neg_sat64(input logic signed [63:0] x);
    neg_sat64 = (x == Min64) ? Max64 : -x;
  endfunction

  logic                 running_q;
  logic [8:0]           pc_q;
  logic [15:0]          cycle_q, cycles_q;
  logic signed [71:0]   acc_q;
  logic signed [39:0]   fe_q;
  logic                 bad_q;
  logic [63:0]          regs_q [Scratch];

  // Decode
  logic [37:0] instr;
  logic [3:0]  op;
  logic [2:0]  mode;
  logic        neg;
  logic [6:0]  dst, ia, ib;
  logic [8:0]  target;
  assign instr  = engine_rom(pc_q);
  assign op     = instr[3:0];
  assign mode   = instr[6:4];
  assign neg    = instr[7];
  assign dst    = instr[14:8];
  assign ia     = instr[21:15];
  assign ib     = instr[28:22];
  assign target = instr[37:29];

  function automatic logic signed [63:0] operand(input logic [6:0] k, input logic [63:0] scratch,
                                                 input logic [`ATMD_CFG_BITS-1:0] cfg,
                                                 input logic [39:0] fe);
    logic [6:0] ki;
    ki = k - FirstInput;
    if (k < FirstInput) operand = engine_constant(k[3:0]);
    else if (k < FirstScratch) operand = engine_input(ki[4:0], cfg, fe);
    else operand = scratch;
  endfunction

  logic signed [63:0] a, b;
  logic [6:0] ra, rb;
  always_comb begin
    ra = ia - FirstScratch;
    rb = ib - FirstScratch;
  end
  assign a = operand(ia, regs_q[ra], cfg_i, fe_q);
  assign b = operand(ib, regs_q[rb], cfg_i, fe_q);

  // Datapath
  /* verilator lint_off UNUSEDSIGNAL */
  logic signed [127:0] prod;  // the roundings take bits 40 and up
  /* verilator lint_on UNUSEDSIGNAL */
  logic signed [63:0]  qcoef, qpole;
  logic signed [63:0]  p;
  logic signed [71:0]  p72, acc_d, sum;
  logic signed [63:0]  store, wdata;
  logic                write;
  logic signed [63:0]  recip_x, recip_y, recip_w;
  logic                recip_bad, recip_neg;

  // The reciprocal's input apart from the block that uses its output.
  always_comb begin
    recip_neg = (op == atmd_pkg::EngineOpRecipSigned) && a[63];
    recip_x = recip_neg ? neg_sat64(a) : a;
  end

  // The reciprocal instruction: started at its first clock, the engine
  // stalled until its done (rec_wait_q: started, not yet done).
  logic is_recip, rec_start, rec_done, rec_wait_q, stall, cut;
  logic [15:0] cost;
  assign is_recip = op == atmd_pkg::EngineOpRecip || op == atmd_pkg::EngineOpRecipSigned;
  assign rec_start = running_q && is_recip && !rec_wait_q && !start_i && !cut;
  assign stall = is_recip && !rec_done;
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_reciprocal u_reciprocal (
    .clk_i, .rst_ni, .clear_i(start_i), .start_i(rec_start), .x_i(recip_x), .f_i(6'd44),
    .busy_o(), .done_o(rec_done), .y_o(recip_y), .bad_o(recip_bad)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  // Product roundings (|prod| <= 2^126): to Q20.44 (drop 44, 64 b), to
  // Q2.38 (drop 50, 40 b) and to Q1.47 by way of Q8.40 as the HLS model
  // (drop 41, 48 b; then drop 3).
  /* verilator lint_off UNUSEDSIGNAL */
  // Bit 0 of each sum is the rounding bit, dropped; q48's two low bits are
  // below the second rounding's half.
  logic signed [84:0] t44;
  logic signed [78:0] t50;
  logic signed [87:0] t41;
  logic signed [46:0] t3;
  logic signed [83:0] r44;
  logic signed [77:0] r50;
  logic signed [86:0] r41;
  logic signed [63:0] p1;
  logic signed [39:0] q40;
  logic signed [47:0] q48;
  /* verilator lint_on UNUSEDSIGNAL */
  always_comb begin
    prod = a * b;  // exact: 64 x 64 signed, widened by the context (one DSP array, not 128 x 128)
    t44 = prod[127:43] + 85'sd1;
    r44 = t44[84:1];
    p1 = (&r44[83:63] || !(|r44[83:63])) ? r44[63:0] : (r44[83] ? Min64 : Max64);
    p = neg ? neg_sat64(p1) : p1;
    p72 = {{8{p[63]}}, p};
    // Quantize the exact product: Q2.38 (88 -> 38 fraction bits), back into
    // Q20.44 exactly; Q1.47 (88 -> 47), back into Q20.44 rounded half up.
    t50 = prod[127:49] + 79'sd1;
    r50 = t50[78:1];
    q40 = (&r50[77:39] || !(|r50[77:39])) ? r50[39:0] : {r50[77], {39{!r50[77]}}};
    qcoef = {{18{q40[39]}}, q40, 6'd0};
    t41 = prod[127:40] + 88'sd1;
    r41 = t41[87:1];
    q48 = (&r41[86:47] || !(|r41[86:47])) ? r41[47:0] : {r41[86], {47{!r41[86]}}};
    t3 = {q48[47], q48[47:2]} + 47'sd1;
    qpole = {{18{t3[46]}}, t3[46:1]};
    recip_w = recip_neg ? -recip_y : recip_y;

    acc_d = acc_q;
    sum = (mode == atmd_pkg::EngineModeStoreAdd) ? acc_q + p72 : acc_q - p72;
    store = (&sum[71:63] || !(|sum[71:63])) ? sum[63:0] : (sum[71] ? Min64 : Max64);
    wdata = p;
    write = 1'b0;
    case (op)
      atmd_pkg::EngineOpMul: begin
        case (mode)
          atmd_pkg::EngineModeWrite: write = 1'b1;
          atmd_pkg::EngineModeLoad: acc_d = p72;
          atmd_pkg::EngineModeLoadNeg: acc_d = -p72;
          atmd_pkg::EngineModeAdd: acc_d = acc_q + p72;
          atmd_pkg::EngineModeSub: acc_d = acc_q - p72;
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

  logic take;
  always_comb begin
    case (op)
      atmd_pkg::EngineOpBranchGt: take = a > b;
      atmd_pkg::EngineOpBranchLe: take = a <= b;
      atmd_pkg::EngineOpBranchCfg: take = engine_cfg_bit(ia[1:0], cfg_i) != neg;
      atmd_pkg::EngineOpJump: take = 1'b1;
      default: take = 1'b0;
    endcase
  end

  // A run is cut before an instruction that would pass MaxCycles clocks
  // (hls: the same rule), so the budget holds on any path.
  assign cost = is_recip ? RecipClocks[15:0] : 16'd1;
  assign cut = !rec_wait_q && ({16'd0, cycle_q} + {16'd0, cost} > MaxCycles);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      running_q <= 1'b0;
      pc_q <= '0;
      cycle_q <= '0;
      cycles_q <= '0;
      acc_q <= '0;
      fe_q <= '0;
      bad_q <= 1'b0;
      rec_wait_q <= 1'b0;
    end else if (start_i) begin
      rec_wait_q <= 1'b0;
      running_q <= 1'b1;
      pc_q <= '0;
      cycle_q <= '0;
      acc_q <= '0;
      fe_q <= fe_i;
      bad_q <= 1'b0;
    end else if (running_q && cut) begin
      running_q <= 1'b0;
      cycles_q <= cycle_q;
      bad_q <= 1'b1;  // out of clocks before the program's end: the set is flagged
    end else if (running_q && stall) begin
      rec_wait_q <= 1'b1;
      cycle_q <= cycle_q + 16'd1;
    end else if (running_q) begin
      rec_wait_q <= 1'b0;
      acc_q <= acc_d;
      pc_q <= take ? target : pc_q + 9'd1;
      cycle_q <= cycle_q + 16'd1;
      if (is_recip && recip_bad) bad_q <= 1'b1;
      if (op == atmd_pkg::EngineOpHalt) begin
        running_q <= 1'b0;
        cycles_q <= cycle_q + 16'd1;
      end
    end
  end

  // Scratch registers, not reset: the program writes each before reading it
  // (tests/hls_coefficient_engine_test.cpp checks this on every run).
  always_ff @(posedge clk_i) begin
    if (running_q && !start_i && !cut && !stall && write && op != atmd_pkg::EngineOpHalt)
      regs_q[dst - FirstScratch] <= wdata;
  end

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
  assign b0_o         = to_q2_38(regs_q[atmd_pkg::EngineOutB0]);
  assign a1_o         = to_q2_38(regs_q[atmd_pkg::EngineOutA1]);
  assign a2_o         = to_q2_38(regs_q[atmd_pkg::EngineOutA2]);
  assign pole_o       = to_q1_47(regs_q[atmd_pkg::EngineOutPole]);
  assign gain_o       = to_q1_47(cfg_i[atmd_pkg::CfgTheta0Lsb +: 64]);
  assign gamma_o      = regs_q[atmd_pkg::EngineOutGamma];
  assign alpha_o      = regs_q[atmd_pkg::EngineOutAlpha];
  assign beta_o       = regs_q[atmd_pkg::EngineOutBeta];
  assign clamped_o    = $signed(regs_q[atmd_pkg::EngineOutClamped]) > 64'sd0;
  assign feasible_o   = $signed(regs_q[atmd_pkg::EngineOutFeasible]) > 64'sd0;
  assign gp_o         = to_q8_40(regs_q[atmd_pkg::EngineOutGp]);
  assign gv_o         = to_q8_40(regs_q[atmd_pkg::EngineOutGv]);
  assign math_error_o = bad_q;

endmodule

`default_nettype wire
