// SPDX-License-Identifier: Apache-2.0
// The configuration between the shadow and the datapath: a check pass over
// the shadow, and a copy pass that puts it in force.
//
//   shadow writes (atmd_axil_regs) -> shadow copy (RAM, 4 lanes x CfgWords x 8)
//   pass_start_i, the check: words 0 .. CfgWords-1 read one per clock
//     (CfgWords + 2 clocks); each word
//       -> eng_*_o: the coefficient engine's staged input bank
//       -> staged_q: only the bits needed at the apply itself (fa_hz, for
//          a LOAD's first run, and the engine's four branch bits)
//       -> at a field's last word, its rules (atmd_config_rules.svh, from
//          hls/config_rules.hpp): two 65-bit comparators, the lowest
//          failing rule kept as the reason; a conditional field's rules
//          count only while the flag in word ChkCondWord (tuner_enable,
//          earlier in the pass) is 1
//   apply_i: the engine's branch bits in force (in eng_cfg_o; the engine
//     swaps its bank at the same edge)
//   copy_start_i, the copy: the same reads again, each word's CfgCoreMask
//     bits into cfg_q (CfgWords + 2 clocks), copy_done_o
//
// The staged configuration is the shadow itself: it does not change from
// a check pass to its apply. atmd_axil_regs takes no write while busy_o is
// high (either pass), refuses shadow writes while a COMMIT is pending, and
// holds a LOAD's response until its restart. So the in-force copy needs no
// second one in flops beside it: at a COMMIT (applied at an update) the
// copy runs in the clocks after the update, when no consumer reads cfg_o
// (each takes its fields at the update or at a sample, and the next sample
// is at least 200 clocks later); at a LOAD and after reset the copy runs
// first and the restart (or the engine's first run) follows its done. A
// configuration is never applied in part: the core starts a copy only
// after a check pass found the shadow valid.
`default_nettype none
`include "atmd_regmap_defines.svh"
`include "atmd_assert.svh"

module atmd_config_store (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  // The shadow's writes, as atmd_axil_regs makes them
  input  logic                      shadow_we_i,
  input  logic [6:0]                shadow_word_i,
  input  logic [31:0]               shadow_wdata_i,
  input  logic [3:0]                shadow_wstrb_i,
  // The check pass
  input  logic                      pass_start_i,
  output logic                      busy_o,
  output logic                      done_o,     // one clock; ok_o, reason_o valid from here
  output logic                      ok_o,       // every rule holds (the last pass)
  output logic [5:0]                reason_o,   // 0, or 1 + the lowest failing rule
  // Configurations
  input  logic                      apply_i,    // the checked one in force (its branch bits)
  input  logic                      copy_start_i,  // the shadow into cfg_o (after a valid check)
  output logic                      copy_done_o,   // one clock; cfg_o complete from here
  output logic [`ATMD_CFG_BITS-1:0] cfg_o,      // in force (CfgCoreMask bits; the rest 0)
  output logic [`ATMD_CFG_BITS-1:0] eng_cfg_o,  // cfg_o with the engine's branch bits as applied
  output logic signed [39:0]        staged_fa_o,  // the last check's fa_hz (a LOAD's first run)
  // The pass's words, for the engine's staged input bank
  output logic                      eng_we_o,
  output logic [6:0]                eng_word_o,
  output logic [31:0]               eng_wdata_o
);

  `include "atmd_config_rules.svh"

  localparam int Words = atmd_pkg::CfgWords;
  localparam logic [6:0] LastWord = 7'(Words - 1);
  // The bits taken by the check pass: what the core and the engine need at
  // the apply's own edge, before a copy (fa_hz; the engine's branch bits,
  // engine_cfg_bit in atmd_coefficient_program.svh).
  localparam logic [atmd_pkg::CfgBits-1:0] EngBitsMask =
      (atmd_pkg::CfgBits'(1) << atmd_pkg::CfgPositionFeedbackLsb) |
      (atmd_pkg::CfgBits'(1) << atmd_pkg::CfgRelativeLsb) |
      (atmd_pkg::CfgBits'(1) << atmd_pkg::CfgVcmLsb) |
      (atmd_pkg::CfgBits'(1) << atmd_pkg::CfgChainCompensationLsb);
  localparam logic [atmd_pkg::CfgBits-1:0] StagedMask =
      EngBitsMask | (atmd_pkg::CfgBits'(40'hff_ffff_ffff) << atmd_pkg::CfgFaHzLsb);

  // ---------------------------------------------------------------------------
  // The pass's copy of the shadow
  // ---------------------------------------------------------------------------
  logic        pass_q, vld_q, done_q, copy_q, cdone_q;
  logic [6:0]  rd_q, wd_q;
  logic [31:0] d;
  for (genvar l = 0; l < 4; l++) begin : g_lane
    atmd_ram_1r1w #(.Words(Words), .Width(8)) u_lane (
      .clk_i, .we_i(shadow_we_i && shadow_wstrb_i[l]), .waddr_i(shadow_word_i),
      .wdata_i(shadow_wdata_i[8*l +: 8]), .re_i(pass_q), .raddr_i(rd_q),
      .rdata_o(d[8*l +: 8])
    );
  end

  // ---------------------------------------------------------------------------
  // The word's field and rules, and the comparisons
  // ---------------------------------------------------------------------------
  logic [ChkBits-1:0]  chk;
  logic [31:0]         lo_q;    // the previous word (a wide field's low half)
  logic signed [64:0]  prev_q;  // the previous field's value
  logic [63:0]         raw, low_mask;
  logic [5:0]          width_m1;
  logic signed [64:0]  value, lo_rhs, hi_rhs;
  logic                lo_fail, hi_fail;
  logic [5:0]          lo_rule, hi_rule, cand;
  logic                cond_q;  // this pass's condition flag (read before the fields it gates)
  logic                rules_on;
  always_comb begin
    chk = cfg_word_check(wd_q);
    width_m1 = chk[ChkWidthLsb +: 6];
    raw = chk[ChkWide] ? {d, lo_q} : {32'd0, d};
    low_mask = {64{1'b1}} >> (6'd63 - width_m1);
    // Stored bits beyond the width are 0 (the shadow's mask): a signed field
    // is sign-extended from its top bit, an unsigned one zero-extended.
    if (chk[ChkSigned] && raw[width_m1]) value = $signed({1'b1, raw | ~low_mask});
    else value = $signed({1'b0, raw});
    lo_rhs = chk[ChkLoPrev] ? prev_q : $signed({chk[ChkLoBoundLsb + 63], chk[ChkLoBoundLsb +: 64]});
    hi_rhs = $signed({chk[ChkHiBoundLsb + 63], chk[ChkHiBoundLsb +: 64]});
    rules_on = chk[ChkLast] && (!chk[ChkCond] || cond_q);
    lo_fail = rules_on && chk[ChkLoEn] && !(chk[ChkLoIncl] ? value >= lo_rhs : value > lo_rhs);
    hi_fail = rules_on && chk[ChkHiEn] && !(chk[ChkHiIncl] ? value <= hi_rhs : value < hi_rhs);
    lo_rule = chk[ChkLoRuleLsb +: 6];
    hi_rule = chk[ChkHiRuleLsb +: 6];
    // The lower of the two failing rules, as 1 + its index (0: none).
    if (lo_fail && (!hi_fail || lo_rule < hi_rule)) cand = lo_rule + 6'd1;
    else if (hi_fail) cand = hi_rule + 6'd1;
    else cand = 6'd0;
  end

  // ---------------------------------------------------------------------------
  // The pass: read address rd_q, the word wd_q one clock later (vld_q)
  // ---------------------------------------------------------------------------
  logic       ok_q;
  logic [5:0] reason_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pass_q <= 1'b0;
      vld_q <= 1'b0;
      done_q <= 1'b0;
      copy_q <= 1'b0;
      cdone_q <= 1'b0;
      rd_q <= '0;
      wd_q <= '0;
      lo_q <= '0;
      prev_q <= '0;
      cond_q <= 1'b0;
      ok_q <= 1'b0;
      reason_q <= '0;
    end else begin
      done_q <= vld_q && !copy_q && wd_q == LastWord;
      cdone_q <= vld_q && copy_q && wd_q == LastWord;
      vld_q <= pass_q;
      wd_q <= rd_q;
      if (pass_start_i || copy_start_i) begin
        pass_q <= 1'b1;
        copy_q <= copy_start_i;
        rd_q <= '0;
      end else if (pass_q) begin
        rd_q <= rd_q + 7'd1;
        if (rd_q == LastWord) pass_q <= 1'b0;
      end
      if (pass_start_i) begin
        ok_q <= 1'b1;
        reason_q <= '0;
      end
      if (vld_q && !copy_q) begin
        lo_q <= d;
        if (chk[ChkLast]) prev_q <= value;
        if (wd_q == ChkCondWord) cond_q <= d[0];
        if (cand != 6'd0) begin
          ok_q <= 1'b0;
          if (reason_q == 6'd0 || cand < reason_q) reason_q <= cand;
        end
      end
    end
  end

  // The staged bits (StagedMask), the engine's bits in force and the
  // configuration in force (CfgCoreMask): the bits outside each mask are
  // constant 0 (no flops).
  logic [atmd_pkg::CfgBits-1:0] staged_q, bits_q, cfg_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      staged_q <= atmd_pkg::CfgReset & StagedMask;
      bits_q <= atmd_pkg::CfgReset & EngBitsMask;
      cfg_q <= atmd_pkg::CfgReset & atmd_pkg::CfgCoreMask;
    end else begin
      for (int w = 0; w < Words; w++) begin
        if (vld_q && wd_q == 7'(w)) begin
          if (!copy_q) staged_q[32*w +: 32] <= d & StagedMask[32*w +: 32];
          else cfg_q[32*w +: 32] <= d & atmd_pkg::CfgCoreMask[32*w +: 32];
        end
      end
      if (apply_i) bits_q <= staged_q & EngBitsMask;
    end
  end

  assign busy_o      = pass_q || vld_q;
  assign done_o      = done_q;
  assign copy_done_o = cdone_q;
  assign ok_o        = ok_q;
  assign reason_o    = reason_q;
  assign cfg_o       = cfg_q;
  assign eng_cfg_o   = (cfg_q & ~EngBitsMask) | bits_q;
  assign staged_fa_o = staged_q[atmd_pkg::CfgFaHzLsb +: 40];
  assign eng_we_o    = vld_q && !copy_q;
  assign eng_word_o  = wd_q;
  assign eng_wdata_o = d;

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh)
  // ---------------------------------------------------------------------------
  // A pass is started only when none runs (the shadow is read once, in order).
  `ATMD_ASSERT(StorePassStartIdle, (pass_start_i || copy_start_i) |-> !busy_o, clk_i, rst_ni)
  `ATMD_ASSERT(StoreOnePassAtATime, !(pass_start_i && copy_start_i), clk_i, rst_ni)
  // The configuration in force changes only in a copy pass, or by its reset
  // (Verilator samples $stable's past value before the reset edge).
`ifdef ATMD_ASSERT_ON
  logic asrt_in_reset_q;  // the clock after reset: the reset value just arrived
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) asrt_in_reset_q <= 1'b1;
    else asrt_in_reset_q <= 1'b0;
  end
`endif
  `ATMD_ASSERT(StoreCfgChangesInCopy,
               !$stable(cfg_q) |-> ($past(vld_q && copy_q) || asrt_in_reset_q), clk_i, rst_ni)
  // The shadow is still while the pass reads it.
  `ATMD_ASSERT(StoreShadowStillInPass, busy_o |-> !shadow_we_i, clk_i, rst_ni)
  // A result is applied only when complete.
  `ATMD_ASSERT(StoreApplyAfterPass, apply_i |-> !busy_o, clk_i, rst_ni)

endmodule

`default_nettype wire
