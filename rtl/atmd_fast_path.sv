// SPDX-License-Identifier: Apache-2.0
// The per-period datapath of the core, bit-exact to the fast path of
// hls/atmd_core.hpp: per channel lowpass -> integrator -> integrator, the
// feedback law, the control window and the output stage, time-multiplexed
// on one multiplier (atmd_mac) by a micro-op program in block RAM
// (generated from host/fast_path_program.cpp; the cycle-accurate model
// host/fast_path_machine.cpp is this module register for register).
//
//   start_i: a1_i, a2_i latched, x + 2 x1 + x2 formed per channel (26 b),
//     relative/position/limit latched (a configuration write during the
//     period acts from the next one), period parity toggled
//   micro-op n in stage 1 at clock n + 2 after start_i:
//     1: RAM read (64 x 16, atmd_ram_1r1w), B operand (30-bit limb pair of
//        a coefficient, the clamped force or a constant), write port (an
//        OUT limb to the RAM), trace captures from OUT
//     2: A operand (15-bit limb of the RAM word, OUT, the low-pass sum or
//        the ramp)
//     3-7: atmd_mac: product (two clocks), column accumulate (carry-saving
//        digits), resolve (two clocks), align, saturate -> OUT, 9 clocks
//        after the micro-op
//   go_i: the window decision (fe_meas_i, fe_valid_i, feasible_i valid),
//     the ramp steps; the output stage's micro-op waits for it
//   done_o: one clock, with every output registered; SampleLength + 2
//     clocks after start_i (170).
//   clear_i: filters, integrators, window and ramp cleared (RESTART), in
//     that clock: the RAM's StateWords state words are masked (written_q,
//     one flop each), an unwritten one reads as 0, so a start_i may follow
//     in the next clock; a sample in flight is dropped.
// Every register-to-register path is one clock: no multicycle path.
`default_nettype none
`include "atmd_assert.svh"

module atmd_fast_path (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               start_i,
  input  logic               clear_i,
  input  logic               go_i,
  // ADC codes, sampled at start_i
  input  logic signed [23:0] a1_i,
  input  logic signed [23:0] a2_i,
  // Coefficient set in force, stable from start_i to done_o
  input  logic signed [39:0] b0_i,
  input  logic signed [39:0] a1c_i,
  input  logic signed [39:0] a2c_i,
  input  logic signed [47:0] pole_i,
  input  logic signed [47:0] gain_i,
  input  logic signed [47:0] gp_i,
  input  logic signed [47:0] gv_i,
  input  logic               feasible_i,
  // Measurement (at go_i) and configuration (at start_i; window and ramp at go_i)
  input  logic signed [39:0] fe_meas_i,
  input  logic               fe_valid_i,
  input  logic               relative_i,
  input  logic               position_i,
  input  logic signed [39:0] window_lo_i,
  input  logic signed [39:0] window_hi_i,
  input  logic signed [39:0] window_edge_tol_i,
  input  logic signed [39:0] window_hysteresis_i,
  input  logic signed [47:0] limit_i,
  input  logic        [31:0] ramp_step_i,
  input  logic signed [39:0] admit_fe_i,  // a new set's frequency
  output logic               admit_o,     // inside the stays-on window
  // Outputs and trace, registered, valid from done_o
  output logic               busy_o,
  output logic               done_o,
  output logic signed [15:0] dac_o,
  output logic               limited_o,
  output logic               dac_saturated_o,
  output logic               window_on_o,
  output logic        [31:0] ramp_o,
  output logic signed [47:0] force_o,
  output logic signed [47:0] command_o,
  output logic signed [47:0] a_tab_o,
  output logic signed [55:0] v_tab_o,
  output logic signed [55:0] x_tab_o,
  output logic signed [47:0] a_abs_o,
  output logic signed [55:0] v_abs_o,
  output logic signed [55:0] x_abs_o
);

  `include "atmd_fast_path_uop.svh"

  // Operand sources (host/fast_path_program.hpp: ASrc, BSrc, Cap).
  localparam logic [2:0] ARam = 3'd0, AOut = 3'd1, ASum0 = 3'd2, ASum1 = 3'd3, ARamp = 3'd4;
  localparam logic [3:0] BB0 = 4'd1, BA1 = 4'd2, BA2 = 4'd3, BPole = 4'd4, BGain = 4'd5,
                         BGp = 4'd6, BGv = 4'd7, BOne = 4'd8, BRel = 4'd9, BClamp = 4'd10;
  localparam logic [3:0] CapATab = 4'd1, CapVTab = 4'd2, CapXTab = 4'd3, CapAAbs = 4'd4,
                         CapVAbs = 4'd5, CapXAbs = 4'd6, CapForce = 4'd7, CapLimited = 4'd8,
                         CapCommand = 4'd9;
  localparam int PcW = 8;
  localparam logic [PcW-1:0] SampleLast = PcW'(SampleLength - 1);
  localparam logic [PcW-1:0] WaitAt = PcW'(WaitPc);

  // ---------------------------------------------------------------------------
  // Sequencer: the ROM word of pc_q arrives a clock later (block RAM)
  // ---------------------------------------------------------------------------
  logic [UopBits-1:0] rom [RomWords];
  `include "atmd_fast_path_rom.svh"

  logic [PcW-1:0]     pc_q;
  logic               run_q, go_seen_q, u1_v_q, par_q;
  logic [UopBits-1:0] rom_q, u1, u2_q, u3_q;
  logic               issue;

  assign issue = run_q && !(pc_q == WaitAt && !go_seen_q);

  always_ff @(posedge clk_i) begin
    rom_q <= rom[pc_q];
  end

  assign u1 = u1_v_q ? rom_q : '0;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pc_q <= '0;
      run_q <= 1'b0;
      go_seen_q <= 1'b0;
      u1_v_q <= 1'b0;
      par_q <= 1'b0;
    end else if (clear_i) begin
      run_q <= 1'b0;
      go_seen_q <= 1'b0;
      u1_v_q <= 1'b0;
      par_q <= 1'b0;
    end else if (start_i) begin
      pc_q <= PcW'(SampleEntry);
      run_q <= 1'b1;
      go_seen_q <= go_i;
      u1_v_q <= 1'b0;
      par_q <= !par_q;
    end else begin
      u1_v_q <= issue;
      if (go_i) go_seen_q <= 1'b1;
      if (issue) begin
        pc_q <= pc_q + PcW'(1);
        if (pc_q == SampleLast) run_q <= 1'b0;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // Sample registers, latched at start_i
  // ---------------------------------------------------------------------------
  logic signed [23:0] x1_q [2];
  logic signed [23:0] x2_q [2];
  logic signed [25:0] sum_q [2];
  logic               rel_q, pos_q;
  logic signed [47:0] limit_q, nlimit_q;

  always_ff @(posedge clk_i) begin
    if (clear_i) begin
      x1_q[0] <= '0;
      x1_q[1] <= '0;
      x2_q[0] <= '0;
      x2_q[1] <= '0;
    end else if (start_i) begin
      sum_q[0] <= 26'(a1_i) + (26'(x1_q[0]) <<< 1) + 26'(x2_q[0]);
      sum_q[1] <= 26'(a2_i) + (26'(x1_q[1]) <<< 1) + 26'(x2_q[1]);
      x2_q[0] <= x1_q[0];
      x2_q[1] <= x1_q[1];
      x1_q[0] <= a1_i;
      x1_q[1] <= a2_i;
      rel_q <= relative_i;
      pos_q <= position_i;
      limit_q <= limit_i;
      nlimit_q <= -limit_i;
    end
  end

  // ---------------------------------------------------------------------------
  // Stage 1: RAM read, B operand, write port, captures
  // ---------------------------------------------------------------------------
  logic [5:0]         raddr, waddr;
  logic [15:0]        rdata, wdata;
  logic               we;
  logic signed [63:0] out;         // OUT (atmd_mac)
  logic signed [47:0] clamp_q;     // clamp(OUT, -limit, limit), a clock behind OUT
  logic               clamp_lim_q;
  logic signed [63:0] bsrc;
  logic signed [30:0] b2_q;
  logic signed [30:0] b3_q;  // +-B, or 0 without a product: no negation after the multiplier
  logic signed [15:0] a3_q;

  always_comb begin
    raddr = u1[Uop_a_addr_Lsb +: Uop_a_addr_W];
    if (u1[Uop_a_pp_Lsb +: Uop_a_pp_W]) raddr[2] = raddr[2] ^ par_q;
    if (u1[Uop_a_p_Lsb +: Uop_a_p_W]) raddr[3:2] = pos_q ? 2'b10 : {1'b0, par_q};
    waddr = u1[Uop_waddr_Lsb +: Uop_waddr_W];
    if (u1[Uop_w_pp_Lsb +: Uop_w_pp_W]) waddr[2] = waddr[2] ^ par_q;
    we = u1[Uop_we_Lsb +: Uop_we_W];
    wdata = u1[Uop_w_top_Lsb +: Uop_w_top_W] ? out[15 * u1[Uop_widx_Lsb +: 2] +: 16]
                                             : {1'b0, out[15 * u1[Uop_widx_Lsb +: 2] +: 15]};
  end

  logic [15:0] ram_rdata;
  atmd_ram_1r1w #(.Words(64), .Width(16)) u_ram (
    .clk_i, .we_i(we), .waddr_i(waddr), .wdata_i(wdata), .re_i(1'b1), .raddr_i(raddr),
    .rdata_o(ram_rdata)
  );

  // The written mask of the state words: cleared with clear_i (and reset),
  // set by a write; looked up with the read address, so it qualifies the
  // RAM's registered word in the next clock. The program never reads a word
  // in the clock it writes it (host/fast_path_program.cpp checks that).
  logic [StateWords-1:0] written_q;
  logic                  rvalid_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      written_q <= '0;
    end else if (clear_i) begin
      written_q <= '0;
    end else if (we && 32'(waddr) < StateWords) begin
      written_q[waddr[$clog2(StateWords)-1:0]] <= 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    rvalid_q <= 32'(raddr) >= StateWords || written_q[raddr[$clog2(StateWords)-1:0]];
  end

  assign rdata = rvalid_q ? ram_rdata : 16'd0;

  always_comb begin
    unique case (u1[Uop_b_src_Lsb +: Uop_b_src_W])
      BB0: bsrc = 64'(b0_i) <<< 8;
      BA1: bsrc = 64'(a1c_i);
      BA2: bsrc = 64'(a2c_i);
      BPole: bsrc = 64'(pole_i);
      BGain: bsrc = 64'(gain_i);
      BGp: bsrc = 64'(gp_i);
      BGv: bsrc = 64'(gv_i);
      BOne: bsrc = 64'sd1;
      BRel: bsrc = rel_q ? -64'sd1 : 64'sd0;
      BClamp: bsrc = 64'(clamp_q);
      default: bsrc = '0;
    endcase
  end

  always_ff @(posedge clk_i) begin
    if (u1[Uop_b_top_Lsb +: Uop_b_top_W]) begin
      b2_q <= bsrc[30 * u1[Uop_b_pair_Lsb +: Uop_b_pair_W] +: 31];
    end else begin
      b2_q <= {1'b0, bsrc[30 * u1[Uop_b_pair_Lsb +: Uop_b_pair_W] +: 30]};
    end
    if (!u2_q[Uop_mac_Lsb]) b3_q <= '0;
    else if (u2_q[Uop_neg_Lsb]) b3_q <= -b2_q;
    else b3_q <= b2_q;
    u2_q <= u1;
    u3_q <= u2_q;
  end

  // Captures: the trace and outputs, from OUT (registers, no reset needed
  // for the bits: done_o qualifies them).
  logic signed [23:0] code;
  assign code = 24'($signed(out[47:25])) + {23'd0, out[24]};  // round half up to Q1.15

  always_ff @(posedge clk_i) begin
    unique case (u1[Uop_cap_Lsb +: Uop_cap_W])
      CapATab: a_tab_o <= out[49:2];
      CapVTab: v_tab_o <= out[55:0];
      CapXTab: x_tab_o <= out[55:0];
      CapAAbs: a_abs_o <= out[49:2];
      CapVAbs: v_abs_o <= out[55:0];
      CapXAbs: x_abs_o <= out[55:0];
      CapForce: force_o <= out[47:0];
      CapLimited: limited_o <= clamp_lim_q;
      CapCommand: begin
        command_o <= out[47:0];
        dac_o <= (code > 24'sd32767) ? 16'sd32767 : (code < -24'sd32768) ? -16'sd32768 : code[15:0];
        dac_saturated_o <= code > 24'sd32768 || code < -24'sd32768;
      end
      default: ;
    endcase
  end

  always_ff @(posedge clk_i) begin
    if ($signed(out[47:0]) > limit_q) begin
      clamp_q <= limit_q;
      clamp_lim_q <= 1'b1;
    end else if ($signed(out[47:0]) < nlimit_q) begin
      clamp_q <= nlimit_q;
      clamp_lim_q <= 1'b1;
    end else begin
      clamp_q <= out[47:0];
      clamp_lim_q <= 1'b0;
    end
  end

  // ---------------------------------------------------------------------------
  // Stage 2: A operand
  // ---------------------------------------------------------------------------
  logic signed [63:0] areg;
  logic [1:0]         aidx;

  always_comb begin
    aidx = u2_q[Uop_a_addr_Lsb +: 2];  // register limbs 0..3
    unique case (u2_q[Uop_a_src_Lsb +: Uop_a_src_W])
      AOut: areg = out;
      ASum0: areg = 64'(sum_q[0]);
      ASum1: areg = 64'(sum_q[1]);
      ARamp: areg = {32'd0, ramp_o};
      default: areg = '0;  // ARam: the RAM word, below
    endcase
  end

  always_ff @(posedge clk_i) begin
    if (u2_q[Uop_a_src_Lsb +: Uop_a_src_W] == ARam) begin
      a3_q <= rdata;
    end else if (u2_q[Uop_a_top_Lsb +: Uop_a_top_W]) begin
      a3_q <= areg[15 * aidx +: 16];
    end else begin
      a3_q <= {1'b0, areg[15 * aidx +: 15]};
    end
  end

  // ---------------------------------------------------------------------------
  // Stages 3-6
  // ---------------------------------------------------------------------------
  atmd_mac u_mac (
    .clk_i, .rst_ni, .a_i(a3_q), .b_i(b3_q),
    .first_i(u3_q[Uop_first_Lsb +: Uop_first_W]),
    .rnd_i(u3_q[Uop_rnd_Lsb +: Uop_rnd_W]), .rpos_i(u3_q[Uop_rpos_Lsb +: Uop_rpos_W]), .emit_i(u3_q[Uop_emit_Lsb +: Uop_emit_W]),
    .keep_i(u3_q[Uop_keep_Lsb +: Uop_keep_W]), .slot_i(u3_q[Uop_slot_Lsb +: Uop_slot_W]), .fin_i(u3_q[Uop_fin_Lsb +: Uop_fin_W]),
    .k_i(u3_q[Uop_k_Lsb +: Uop_k_W]), .fs_i(u3_q[Uop_fs_Lsb +: Uop_fs_W]), .outw48_i(u3_q[Uop_outw_Lsb +: Uop_outw_W]),
    .lsh2_i(u3_q[Uop_lsh2_Lsb +: Uop_lsh2_W]), .out_o(out)
  );

  // ---------------------------------------------------------------------------
  // Window and ramp, at go_i
  // ---------------------------------------------------------------------------
  logic        on;
  logic [32:0] up;
  logic [31:0] ramp_q;
  localparam logic [32:0] One = 33'd1 <<< 31;

  atmd_control_window u_control_window (
    .clk_i, .rst_ni, .strobe_i(go_i), .clear_i, .fe_i(fe_meas_i), .valid_i(fe_valid_i),
    .feasible_i, .lo_i(window_lo_i), .hi_i(window_hi_i), .edge_tol_i(window_edge_tol_i),
    .hysteresis_i(window_hysteresis_i), .admit_fe_i, .on_o(on), .on_q_o(window_on_o), .admit_o
  );

  assign up = {1'b0, ramp_q} + {1'b0, ramp_step_i};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ramp_q <= '0;
    end else if (clear_i) begin
      ramp_q <= '0;
    end else if (go_i) begin
      if (on) ramp_q <= (up >= One) ? One[31:0] : up[31:0];
      else ramp_q <= (ramp_q <= ramp_step_i) ? 32'd0 : ramp_q - ramp_step_i;
    end
  end
  assign ramp_o = ramp_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      done_o <= 1'b0;
    end else begin
      done_o <= u1[Uop_done_Lsb +: Uop_done_W];
    end
  end

  assign busy_o = run_q || u1_v_q;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // The program's layout as the sequencer assumes it: the 8-bit pc spans the
  // ROM, which is the sample program, the wait inside it; the state words
  // are the mask's.
  `ATMD_ASSERT_INIT(FpRomFitsPc, RomWords <= 256)
  `ATMD_ASSERT_INIT(FpRomLayout, RomWords == SampleLength && WaitPc < SampleLength &&
                                 SampleEntry == 0 && StateWords == 32)
  // A run stays inside the program.
  `ATMD_ASSERT(FpPcInSample, run_q |-> pc_q <= SampleLast, clk_i, rst_ni)
  // A start in flight would restart the program over a half-finished period.
  `ATMD_ASSERT(FpStartWhenIdle, (start_i && !clear_i) |-> !busy_o, clk_i, rst_ni)
  // done_o is one clock (the core registers its outputs on it).
  `ATMD_ASSERT(FpDoneOneClock, done_o |=> !done_o, clk_i, rst_ni)
  // The RAM's one write port has one writer: stage 1's micro-op, never a bubble.
  `ATMD_ASSERT(FpRamWriteFromUop, we |-> u1_v_q, clk_i, rst_ni)
  // The RAM returns the old word on a read of the word written in the same
  // clock; the program never relies on that (no product reads it there).
  `ATMD_ASSERT(FpRamNoReadOfWrite, (we && u1[Uop_mac_Lsb] &&
                                    u1[Uop_a_src_Lsb +: Uop_a_src_W] == ARam) |-> waddr != raddr,
               clk_i, rst_ni)
  // A clear leaves nothing running: the next clock may start a sample.
  `ATMD_ASSERT(FpClearStopsTheRun, clear_i |=> !busy_o, clk_i, rst_ni)

endmodule

`default_nettype wire
