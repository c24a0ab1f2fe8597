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

  `include "atmd_regmap.svh"
  `include "atmd_coefficient_program.svh"

  localparam int MaxCycles = 3000;  // hls: kEngineMaxCycles
  localparam int RecipClocks = 48;  // hls: kEngineRecipClocks (atmd_reciprocal, start to done)
  localparam int Scratch = 80;

  localparam logic [3:0] OpMul = 4'd0, OpRecip = 4'd1, OpRecipSigned = 4'd2, OpQuant = 4'd3,
                         OpBranchGt = 4'd4, OpBranchLe = 4'd5, OpBranchCfg = 4'd6, OpJump = 4'd7,
                         OpHalt = 4'd8;
  localparam logic [2:0] ModeWrite = 3'd0, ModeLoad = 3'd1, ModeLoadNeg = 3'd2, ModeAdd = 3'd3,
                         ModeSub = 3'd4, ModeStoreAdd = 3'd5;  // 6: store-sub

  localparam logic signed [127:0] Max64 = (128'sd1 <<< 63) - 128'sd1;
  localparam logic signed [127:0] Min64 = -(128'sd1 <<< 63);

  // Saturate a wide signed value to 64 bits.
  function automatic logic signed [63:0] sat64(input logic signed [127:0] x);
    if (x > Max64) sat64 = Max64[63:0];
    else if (x < Min64) sat64 = Min64[63:0];
    else sat64 = x[63:0];
  endfunction

  // Round half up to w fraction bits fewer and saturate to n bits, result
  // sign-extended to 128 bits (the AP_RND, AP_SAT assignment).
  function automatic logic signed [127:0] round_sat(input logic signed [127:0] x,
                                                    input int drop,
                                                    input int n);
    logic signed [127:0] r, hi, lo;
    r = (x + (128'sd1 <<< (drop - 1))) >>> drop;
    hi = (128'sd1 <<< (n - 1)) - 128'sd1;
    lo = -(128'sd1 <<< (n - 1));
    if (r > hi) round_sat = hi;
    else if (r < lo) round_sat = lo;
    else round_sat = r;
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
    ki = k - 7'd16;
    if (k < 7'd16) operand = engine_constant(k[3:0]);
    else if (k < 7'd48) operand = engine_input(ki[4:0], cfg, fe);
    else operand = scratch;
  endfunction

  logic signed [63:0] a, b;
  logic [6:0] ra, rb;
  always_comb begin
    ra = ia - 7'd48;
    rb = ib - 7'd48;
  end
  assign a = operand(ia, regs_q[ra], cfg_i, fe_q);
  assign b = operand(ib, regs_q[rb], cfg_i, fe_q);

  // Datapath
  logic signed [127:0] prod, p1w, pw, qcoef, qpole;
  logic signed [63:0]  p;
  logic signed [71:0]  p72, acc_d, sum;
  logic signed [63:0]  store, wdata;
  logic                write;
  logic signed [63:0]  recip_x, recip_y, recip_w;
  logic                recip_bad, recip_neg;

  // The reciprocal's input apart from the block that uses its output.
  always_comb begin
    recip_neg = (op == OpRecipSigned) && a[63];
    recip_x = recip_neg ? sat64(-{{64{a[63]}}, a}) : a;
  end

  // The reciprocal instruction: started at its first clock, the engine
  // stalled until its done (rec_wait_q: started, not yet done).
  logic is_recip, rec_start, rec_done, rec_wait_q, stall, cut;
  logic [15:0] cost;
  assign is_recip = op == OpRecip || op == OpRecipSigned;
  assign rec_start = running_q && is_recip && !rec_wait_q && !start_i && !cut;
  assign stall = is_recip && !rec_done;
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_reciprocal u_reciprocal (
    .clk_i, .rst_ni, .clear_i(start_i), .start_i(rec_start), .x_i(recip_x), .f_i(6'd44),
    .busy_o(), .done_o(rec_done), .y_o(recip_y), .bad_o(recip_bad)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  always_comb begin
    prod = a * b;  // exact: 64 x 64 signed, widened by the context (one DSP array, not 128 x 128)
    p1w = round_sat(prod, 44, 64);
    pw = neg ? -p1w : p1w;
    p = sat64(pw);
    p72 = {{8{p[63]}}, p};
    // Quantize the exact product: Q2.38 (88 -> 38 fraction bits), back into
    // Q20.44 exactly; Q1.47 (88 -> 47), back into Q20.44 rounded half up.
    qcoef = round_sat(prod, 50, 40) <<< 6;
    qpole = round_sat(round_sat(prod, 41, 48), 3, 64);
    recip_w = recip_neg ? -recip_y : recip_y;

    acc_d = acc_q;
    sum = (mode == ModeStoreAdd) ? acc_q + p72 : acc_q - p72;
    store = sat64({{56{sum[71]}}, sum});
    wdata = p;
    write = 1'b0;
    case (op)
      OpMul: begin
        case (mode)
          ModeWrite: write = 1'b1;
          ModeLoad: acc_d = p72;
          ModeLoadNeg: acc_d = -p72;
          ModeAdd: acc_d = acc_q + p72;
          ModeSub: acc_d = acc_q - p72;
          default: begin  // store-add, store-sub
            wdata = store;
            acc_d = {{8{store[63]}}, store};
            write = 1'b1;
          end
        endcase
      end
      OpRecip, OpRecipSigned: begin
        wdata = recip_w;
        write = 1'b1;
      end
      OpQuant: begin
        wdata = (mode == 3'd0) ? qcoef[63:0] : qpole[63:0];
        write = 1'b1;
      end
      default: ;
    endcase
  end

  logic take;
  always_comb begin
    case (op)
      OpBranchGt: take = a > b;
      OpBranchLe: take = a <= b;
      OpBranchCfg: take = engine_cfg_bit(ia[1:0], cfg_i) != neg;
      OpJump: take = 1'b1;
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
      if (op == OpHalt) begin
        running_q <= 1'b0;
        cycles_q <= cycle_q + 16'd1;
      end
    end
  end

  // Scratch registers, not reset: the program writes each before reading it
  // (tests/hls_coefficient_engine_test.cpp checks this on every run).
  always_ff @(posedge clk_i) begin
    if (running_q && !start_i && !cut && !stall && write && op != OpHalt)
      regs_q[dst - 7'd48] <= wdata;
  end

  // Results: scratch 0..15 hold them (hls: engine::kOut*).
  function automatic logic signed [39:0] to_q2_38(input logic [63:0] x);
    logic signed [127:0] r;
    r = round_sat({{64{x[63]}}, x}, 6, 40);
    to_q2_38 = r[39:0];
  endfunction
  function automatic logic signed [47:0] to_q8_40(input logic [63:0] x);
    logic signed [127:0] r;
    r = round_sat({{64{x[63]}}, x}, 4, 48);
    to_q8_40 = r[47:0];
  endfunction
  // Q20.44 -> Q1.47: three more fraction bits, exact; saturated.
  function automatic logic signed [47:0] to_q1_47(input logic [63:0] x);
    logic signed [127:0] r, hi, lo;
    r = {{64{x[63]}}, x} <<< 3;
    hi = (128'sd1 <<< 47) - 128'sd1;
    lo = -(128'sd1 <<< 47);
    if (r > hi) r = hi;
    else if (r < lo) r = lo;
    to_q1_47 = r[47:0];
  endfunction

  assign busy_o       = running_q;
  assign cycles_o     = cycles_q;
  assign fe_o         = fe_q;
  assign b0_o         = to_q2_38(regs_q[1]);
  assign a1_o         = to_q2_38(regs_q[4]);
  assign a2_o         = to_q2_38(regs_q[5]);
  assign pole_o       = to_q1_47(regs_q[6]);
  assign gain_o       = to_q1_47(cfg_i[CfgTheta0Lsb +: 64]);
  assign gamma_o      = regs_q[7];
  assign alpha_o      = regs_q[8];
  assign beta_o       = regs_q[10];
  assign clamped_o    = $signed(regs_q[12]) > 64'sd0;
  assign feasible_o   = $signed(regs_q[13]) > 64'sd0;
  assign gp_o         = to_q8_40(regs_q[14]);
  assign gv_o         = to_q8_40(regs_q[15]);
  assign math_error_o = bad_q;

endmodule

`default_nettype wire
