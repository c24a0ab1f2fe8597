// SPDX-License-Identifier: Apache-2.0
// AXI4-Lite slave with the core's register map (rtl/generated/atmd_pkg.sv,
// generated from host/register_map.cpp): the shadow configuration, the
// CTRL command bits and the read-only status and trace registers.
//
// Each channel (AW, W, AR) enters through a skid buffer (atmd_axil_skid):
// READY is registered, low in reset, and AW and W are taken independently,
// in either order. A write is done when both are present and the B channel
// is free; BVALID comes the clock after, held with BRESP until BREADY. A
// read likewise: RDATA and RRESP registered, held until RREADY. With
// BREADY/RREADY high, writes and reads each run at one per clock.
//
// Addresses: the word is addr[11:2]; addr[1:0] are ignored, and WSTRB
// selects the byte lanes written (a byte or halfword store writes its lanes
// of the word, at any address). SLVERR on an unmapped word. Bits beyond a
// field's width are not stored and read as 0. Writes only reach the
// shadow: the core checks and applies it on COMMIT or LOAD. While a COMMIT
// is pending (from the CTRL write until the core applies or rejects it at
// its next update; STATUS.commit_pending), shadow writes are refused with
// SLVERR and change nothing: the set applied is the one written before the
// COMMIT, whole.
//
// The shadow is RAM (four byte lanes of CfgWords x 8): this block's copy
// answers reads, atmd_config_store's copy (the same writes, shadow_*_o)
// feeds its check pass. After reset the reset configuration is written into
// both (CfgWords clocks, no transfer taken), then init_done_o. A COMMIT or
// RESTART | LOAD's write response waits for the core's check pass
// (pass_done_i, about CfgWords clocks), so that when the master has its
// response the command has been taken; no write is taken while a pass runs.
//
// 64-bit values (FE, PERIOD, GP, GV, BETA, the tuner's): reading the low word latches the
// high word; reading that register's high word next returns the latched
// half, so an update between the two reads cannot tear the value. A high
// word read without its low word first returns the live half.
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_axil_regs #(
  parameter int CfgWordsPort = `ATMD_CFG_BITS / 32
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  // AXI4-Lite slave (READY registered, low in reset)
  input  logic [11:0]               awaddr_i,
  input  logic                      awvalid_i,
  output logic                      awready_o,
  input  logic [31:0]               wdata_i,
  input  logic [3:0]                wstrb_i,
  input  logic                      wvalid_i,
  output logic                      wready_o,
  output logic [1:0]                bresp_o,
  output logic                      bvalid_o,
  input  logic                      bready_i,
  input  logic [11:0]               araddr_i,
  input  logic                      arvalid_i,
  output logic                      arready_o,
  output logic [31:0]               rdata_o,
  output logic [1:0]                rresp_o,
  output logic                      rvalid_o,
  input  logic                      rready_i,
  // To the core: the shadow's writes (word, masked data, lanes) for the
  // configuration store's copy
  output logic                      shadow_we_o,
  output logic [6:0]                shadow_word_o,
  output logic [31:0]               shadow_wdata_o,
  output logic [3:0]                shadow_wstrb_o,
  output logic                      init_done_o,  // the reset configuration written: one clock
  input  logic                      pass_busy_i,  // the core's check pass runs: no write taken
  input  logic                      pass_done_i,  // it ended: a waiting CTRL response goes out
  output logic                      commit_o,   // CTRL pulses, one clock
  output logic                      restart_o,
  output logic                      load_o,
  output logic [CfgWordsPort-1:0]   written_o,  // words written since clear_written_i
  input  logic                      clear_written_i,
  // From the core
  input  logic                      shadow_lock_i,  // a COMMIT pending: shadow writes refused
  input  logic [17:0]               status_i,
  input  logic [39:0]               fe_i,
  input  logic [47:0]               period_i,
  input  logic [47:0]               gp_i,
  input  logic [47:0]               gv_i,
  input  logic [63:0]               beta_i,
  input  logic [15:0]               cycles_i,
  input  logic [31:0]               periods_i,
  input  logic [15:0]               overruns_i,
  input  logic [5:0]                reason_i,
  output logic [23:0]               wd_timeout_o,  // the WATCHDOG register
  // The self-tuner: TUNER_CTRL's command (one clock; refused while one
  // waits), TUNER_BIN and the data registers TUNER_STIFFNESS, TUNER_BETA
  // (a read command's result written back: tuner_rd_we_i), its status.
  output logic                      tuner_cmd_o,
  output logic [2:0]                tuner_op_o,   // the command, atmd_pkg::TunerCmd*
  output logic [8:0]                tuner_bin_o,
  output logic [63:0]               tuner_stiff_o,
  output logic [63:0]               tuner_beta_o,
  input  logic                      tuner_pend_i,
  input  logic                      tuner_rd_we_i,
  input  logic [63:0]               tuner_rd_stiff_i,
  input  logic [63:0]               tuner_rd_beta_i,
  input  logic [8:0]                tuner_bins_i,
  input  logic                      tuner_frozen_i,
  input  logic [31:0]               tuner_updates_i,
  input  logic [31:0]               tuner_reflexes_i,
  input  logic [31:0]               tuner_looks_i,
  input  logic [63:0]               tuner_err_re_i,
  input  logic [63:0]               tuner_err_im_i,
  input  logic [63:0]               tuner_noise_i
);


  localparam logic [1:0] RespOkay = 2'b00, RespSlvErr = 2'b10;

  logic               bvalid_q, rvalid_q;
  logic [1:0]         bresp_q, rresp_q;
  logic [31:0]        rdata_q;
  logic               commit_q, restart_q, load_q;
  logic [atmd_pkg::CfgWords-1:0] written_q;
  logic [23:0]         wd_timeout_q;
  logic                tuner_cmd_q;
  logic [2:0]          tuner_op_q;
  logic [8:0]          tuner_bin_q;
  logic [63:0]         tuner_stiff_q, tuner_beta_q;

  // Configuration word index of a word address, and whether it is one.
  function automatic logic [9:0] cfg_word(input logic [11:2] word_addr);
    cfg_word = word_addr - atmd_pkg::RegConfigBase[11:2];
  endfunction
  function automatic logic is_cfg(input logic [11:2] word_addr);
    is_cfg = word_addr >= atmd_pkg::RegConfigBase[11:2] && cfg_word(word_addr) < atmd_pkg::CfgWords[9:0];
  endfunction

  // ---------------------------------------------------------------------------
  // Channel input stages
  // ---------------------------------------------------------------------------
  logic        aw_valid, w_valid, ar_valid, do_write, do_read;
  logic [11:2] aw_word, ar_word;
  logic [31:0] w_data;
  logic [3:0]  w_strb;
  /* verilator lint_off UNUSEDSIGNAL */
  logic [1:0]  aw_low, ar_low;  // ignored: WSTRB selects the lanes
  /* verilator lint_on UNUSEDSIGNAL */

  atmd_axil_skid #(.W(12)) u_aw (
    .clk_i, .rst_ni, .valid_i(awvalid_i), .ready_o(awready_o), .data_i(awaddr_i),
    .out_valid_o(aw_valid), .out_data_o({aw_word, aw_low}), .pop_i(do_write)
  );
  atmd_axil_skid #(.W(36)) u_w (
    .clk_i, .rst_ni, .valid_i(wvalid_i), .ready_o(wready_o), .data_i({wstrb_i, wdata_i}),
    .out_valid_o(w_valid), .out_data_o({w_strb, w_data}), .pop_i(do_write)
  );
  atmd_axil_skid #(.W(12)) u_ar (
    .clk_i, .rst_ni, .valid_i(arvalid_i), .ready_o(arready_o), .data_i(araddr_i),
    .out_valid_o(ar_valid), .out_data_o({ar_word, ar_low}), .pop_i(do_read)
  );

  logic init_q, bwait_q;  // the reset configuration being written; a CTRL response waiting
  // Not while the reset configuration is written, nor in the clock its pass
  // starts (init_done_o): that pass's result is the reset configuration.
  assign do_write = aw_valid && w_valid && (!bvalid_q || bready_i) && !init_q && !init_done_o &&
                    !bwait_q && !pass_busy_i;
  localparam int CfgIdxW = $clog2(atmd_pkg::CfgWords);
  // A configuration word's index (is_cfg checked: in range).
  function automatic logic [CfgIdxW-1:0] cfg_idx(input logic [11:2] word_addr);
    cfg_idx = CfgIdxW'(cfg_word(word_addr));
  endfunction
  logic [CfgIdxW-1:0] aw_cfg_idx;
  assign aw_cfg_idx = cfg_idx(aw_word);
  assign do_read  = ar_valid && (!rvalid_q || rready_i) && !init_q;

  // A configuration word's writable bits and its reset value (a constant
  // table; static, as Icarus 11 needs for a loop in a function).
  function logic [31:0] cfg_const_word(input logic [atmd_pkg::CfgBits-1:0] v,
                                       input logic [CfgIdxW-1:0] k);
    cfg_const_word = 32'd0;
    for (int w = 0; w < atmd_pkg::CfgWords; w++) begin
      if (k == CfgIdxW'(w)) cfg_const_word = v[32*w +: 32];
    end
  endfunction

  // The shadow's writes: from AXI, or the reset configuration after reset.
  logic               shadow_we, shadow_lock_refused;
  logic [CfgIdxW-1:0] init_word_q, shadow_idx;
  logic [31:0]        shadow_wdata;
  logic [3:0]         shadow_wstrb;
  assign shadow_lock_refused = is_cfg(aw_word) && shadow_lock_i;
  assign shadow_we = init_q || (do_write && is_cfg(aw_word) && !shadow_lock_i);
  assign shadow_idx = init_q ? init_word_q : aw_cfg_idx;
  assign shadow_wdata = init_q ? cfg_const_word(atmd_pkg::CfgReset, init_word_q)
                               : w_data & cfg_const_word(atmd_pkg::CfgMask, aw_cfg_idx);
  assign shadow_wstrb = init_q ? 4'hf : w_strb;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      init_q <= 1'b1;
      init_word_q <= '0;
      init_done_o <= 1'b0;
    end else begin
      init_done_o <= 1'b0;
      if (init_q) begin
        init_word_q <= init_word_q + 1'b1;
        if (init_word_q == CfgIdxW'(atmd_pkg::CfgWords - 1)) begin
          init_q <= 1'b0;
          init_done_o <= 1'b1;
        end
      end
    end
  end

  // This block's copy, for reads: the word read holds (RAM read enable)
  // while its response waits for RREADY.
  logic               shadow_re, rsel_cfg_q;
  logic [CfgIdxW-1:0] ar_cfg_idx;
  logic [31:0]        shadow_rdata;
  assign ar_cfg_idx = cfg_idx(ar_word);
  assign shadow_re = do_read && is_cfg(ar_word);
  for (genvar l = 0; l < 4; l++) begin : g_shadow_lane
    atmd_ram_1r1w #(.Words(atmd_pkg::CfgWords), .Width(8)) u_lane (
      .clk_i, .we_i(shadow_we && shadow_wstrb[l]), .waddr_i(shadow_idx),
      .wdata_i(shadow_wdata[8*l +: 8]), .re_i(shadow_re), .raddr_i(ar_cfg_idx),
      .rdata_o(shadow_rdata[8*l +: 8])
    );
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      bvalid_q <= 1'b0;
      bresp_q <= RespOkay;
      commit_q <= 1'b0;
      restart_q <= 1'b0;
      load_q <= 1'b0;
      written_q <= '0;
      wd_timeout_q <= atmd_pkg::WatchdogDefault;
      bwait_q <= 1'b0;
      tuner_cmd_q <= 1'b0;
      tuner_op_q <= '0;
      tuner_bin_q <= '0;
      tuner_stiff_q <= '0;
      tuner_beta_q <= '0;
    end else begin
      if (clear_written_i) written_q <= '0;
      tuner_cmd_q <= 1'b0;
      if (tuner_rd_we_i) begin
        tuner_stiff_q <= tuner_rd_stiff_i;
        tuner_beta_q <= tuner_rd_beta_i;
      end
      commit_q <= 1'b0;
      restart_q <= 1'b0;
      load_q <= 1'b0;
      if (bvalid_q && bready_i) bvalid_q <= 1'b0;
      if (bwait_q && pass_done_i) begin
        bwait_q <= 1'b0;
        bvalid_q <= 1'b1;
      end
      if (do_write) begin
        bvalid_q <= 1'b1;
        bresp_q <= RespOkay;
        if (shadow_lock_refused) begin
          bresp_q <= RespSlvErr;
        end else if (is_cfg(aw_word)) begin
          if (w_strb != 4'd0) written_q[aw_cfg_idx] <= 1'b1;
        end else if (aw_word == atmd_pkg::RegWatchdogAddr[11:2]) begin
          for (int k = 0; k < 3; k++) begin
            if (w_strb[k]) wd_timeout_q[8*k +: 8] <= w_data[8*k +: 8];
          end
        end else if (aw_word == atmd_pkg::RegTunerBinAddr[11:2]) begin
          if (w_strb[0]) tuner_bin_q[7:0] <= w_data[7:0];
          if (w_strb[1]) tuner_bin_q[8] <= w_data[8];
        end else if (aw_word == atmd_pkg::RegTunerStiffnessAddr[11:2] ||
                     aw_word == atmd_pkg::RegTunerStiffnessAddr[11:2] + 10'd1 ||
                     aw_word == atmd_pkg::RegTunerBetaAddr[11:2] ||
                     aw_word == atmd_pkg::RegTunerBetaAddr[11:2] + 10'd1) begin
          // TUNER_STIFFNESS and TUNER_BETA: low word, then high word at +4
          for (int k = 0; k < 4; k++) begin
            if (w_strb[k]) begin
              if (aw_word == atmd_pkg::RegTunerStiffnessAddr[11:2])
                tuner_stiff_q[8*k +: 8] <= w_data[8*k +: 8];
              else if (aw_word == atmd_pkg::RegTunerStiffnessAddr[11:2] + 10'd1)
                tuner_stiff_q[32 + 8*k +: 8] <= w_data[8*k +: 8];
              else if (aw_word == atmd_pkg::RegTunerBetaAddr[11:2])
                tuner_beta_q[8*k +: 8] <= w_data[8*k +: 8];
              else
                tuner_beta_q[32 + 8*k +: 8] <= w_data[8*k +: 8];
            end
          end
        end else if (aw_word == atmd_pkg::RegTunerCtrlAddr[11:2]) begin
          // atmd_pkg::TunerCmd*; refused while one waits (tuner_pend_i, or
          // taken last clock).
          if (!w_strb[0] || w_data[2:0] == 3'd0) begin
            // no command
          end else if (w_data[2:0] <= atmd_pkg::TunerCmdLast && !tuner_pend_i && !tuner_cmd_q) begin
            tuner_cmd_q <= 1'b1;
            tuner_op_q <= w_data[2:0];
          end else begin
            bresp_q <= RespSlvErr;
          end
        end else if (aw_word == atmd_pkg::RegCtrlAddr[11:2]) begin
          // Commands: COMMIT (1), RESTART (2), RESTART | LOAD (6), none (0);
          // any other combination (LOAD alone, COMMIT with RESTART) is
          // refused with SLVERR and does nothing.
          if (!w_strb[0] || w_data[2:0] == 3'd0) begin
            // no command
          end else if (w_data[2:0] == atmd_pkg::CtrlCommit || w_data[2:0] == atmd_pkg::CtrlRestart ||
                       w_data[2:0] == (atmd_pkg::CtrlRestart | atmd_pkg::CtrlLoad)) begin
            commit_q <= w_data[atmd_pkg::CtrlCommitBit];
            restart_q <= w_data[atmd_pkg::CtrlRestartBit];
            load_q <= w_data[atmd_pkg::CtrlLoadBit];
            // COMMIT and LOAD answer when the core's check pass is done.
            if (w_data[atmd_pkg::CtrlCommitBit] || w_data[atmd_pkg::CtrlLoadBit]) begin
              bvalid_q <= 1'b0;
              bwait_q <= 1'b1;
            end
          end else begin
            bresp_q <= RespSlvErr;
          end
        end else begin
          bresp_q <= RespSlvErr;
        end
      end
    end
  end

  // ---------------------------------------------------------------------------
  // Reads, with the high-word snapshot of the 64-bit values
  // ---------------------------------------------------------------------------
  logic [31:0] snap_q;       // the high word latched by a low-word read
  logic [11:2] snap_word_q;  // the high word's address it belongs to
  logic        snap_valid_q;
  logic        snap_take;     // this read is a 64-bit low word
  logic [31:0] snap_d;        // its high word
  logic        snap_hit;

  logic [31:0] rd;
  logic        rd_ok;
  logic [11:0] ar_addr;
  assign ar_addr = {ar_word, 2'b00};
  assign snap_hit = snap_valid_q && snap_word_q == ar_word;
  always_comb begin
    rd = 32'd0;
    rd_ok = 1'b1;
    snap_take = 1'b1;
    snap_d = 32'd0;
    if (is_cfg(ar_word)) begin
      rd = 32'd0;  // the shadow RAM's word, selected at the output
      snap_take = 1'b0;
    end else begin
      case (ar_addr)
        atmd_pkg::RegFeAddr: begin
          rd = fe_i[31:0];
          snap_d = {{24{fe_i[39]}}, fe_i[39:32]};
        end
        atmd_pkg::RegPeriodAddr: begin
          rd = period_i[31:0];
          snap_d = {{16{period_i[47]}}, period_i[47:32]};
        end
        atmd_pkg::RegGPAddr: begin
          rd = gp_i[31:0];
          snap_d = {{16{gp_i[47]}}, gp_i[47:32]};
        end
        atmd_pkg::RegGVAddr: begin
          rd = gv_i[31:0];
          snap_d = {{16{gv_i[47]}}, gv_i[47:32]};
        end
        atmd_pkg::RegBetaAddr: begin
          rd = beta_i[31:0];
          snap_d = beta_i[63:32];
        end
        atmd_pkg::RegTunerStiffnessAddr: begin
          rd = tuner_stiff_q[31:0];
          snap_d = tuner_stiff_q[63:32];
        end
        atmd_pkg::RegTunerBetaAddr: begin
          rd = tuner_beta_q[31:0];
          snap_d = tuner_beta_q[63:32];
        end
        atmd_pkg::RegTunerErrorReAddr: begin
          rd = tuner_err_re_i[31:0];
          snap_d = tuner_err_re_i[63:32];
        end
        atmd_pkg::RegTunerErrorImAddr: begin
          rd = tuner_err_im_i[31:0];
          snap_d = tuner_err_im_i[63:32];
        end
        atmd_pkg::RegTunerNoiseAddr: begin
          rd = tuner_noise_i[31:0];
          snap_d = tuner_noise_i[63:32];
        end
        default: begin
          snap_take = 1'b0;
          case (ar_addr)
            atmd_pkg::RegIdAddr: rd = atmd_pkg::RegIdValue;
            atmd_pkg::RegVersionAddr: rd = atmd_pkg::RegmapVersion[31:0];
            atmd_pkg::RegCtrlAddr: rd = 32'd0;
            atmd_pkg::RegStatusAddr: rd = {14'd0, status_i};
            atmd_pkg::RegFeAddr + 12'h4: rd = snap_hit ? snap_q : {{24{fe_i[39]}}, fe_i[39:32]};
            atmd_pkg::RegPeriodAddr + 12'h4: rd = snap_hit ? snap_q : {{16{period_i[47]}}, period_i[47:32]};
            atmd_pkg::RegGPAddr + 12'h4: rd = snap_hit ? snap_q : {{16{gp_i[47]}}, gp_i[47:32]};
            atmd_pkg::RegGVAddr + 12'h4: rd = snap_hit ? snap_q : {{16{gv_i[47]}}, gv_i[47:32]};
            atmd_pkg::RegBetaAddr + 12'h4: rd = snap_hit ? snap_q : beta_i[63:32];
            atmd_pkg::RegEngineCyclesAddr: rd = {16'd0, cycles_i};
            atmd_pkg::RegPeriodsAddr: rd = periods_i;
            atmd_pkg::RegStrobeOverrunsAddr: rd = {16'd0, overruns_i};
            atmd_pkg::RegConfigRejectReasonAddr: rd = {26'd0, reason_i};
            atmd_pkg::RegWatchdogAddr: rd = {8'd0, wd_timeout_q};
            atmd_pkg::RegTunerCtrlAddr: rd = {31'd0, tuner_pend_i || tuner_cmd_q};
            atmd_pkg::RegTunerBinAddr: rd = {23'd0, tuner_bin_q};
            atmd_pkg::RegTunerStiffnessAddr + 12'h4: rd = snap_hit ? snap_q : tuner_stiff_q[63:32];
            atmd_pkg::RegTunerBetaAddr + 12'h4: rd = snap_hit ? snap_q : tuner_beta_q[63:32];
            atmd_pkg::RegTunerUpdatesAddr: rd = tuner_updates_i;
            atmd_pkg::RegTunerReflexesAddr: rd = tuner_reflexes_i;
            atmd_pkg::RegTunerLooksAddr: rd = tuner_looks_i;
            atmd_pkg::RegTunerStatusAddr:
              rd = {21'd0, tuner_pend_i || tuner_cmd_q, tuner_frozen_i, tuner_bins_i};
            atmd_pkg::RegTunerErrorReAddr + 12'h4: rd = snap_hit ? snap_q : tuner_err_re_i[63:32];
            atmd_pkg::RegTunerErrorImAddr + 12'h4: rd = snap_hit ? snap_q : tuner_err_im_i[63:32];
            atmd_pkg::RegTunerNoiseAddr + 12'h4: rd = snap_hit ? snap_q : tuner_noise_i[63:32];
            default: rd_ok = 1'b0;
          endcase
        end
      endcase
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rvalid_q <= 1'b0;
      rdata_q <= 32'd0;
      rresp_q <= RespOkay;
      snap_valid_q <= 1'b0;
      snap_q <= 32'd0;
      snap_word_q <= '0;
      rsel_cfg_q <= 1'b0;
    end else begin
      if (rvalid_q && rready_i) rvalid_q <= 1'b0;
      if (do_read) begin
        rvalid_q <= 1'b1;
        rdata_q <= rd;
        rsel_cfg_q <= is_cfg(ar_word);
        rresp_q <= rd_ok ? RespOkay : RespSlvErr;
        // Any other read ends a snapshot: it belongs to the next read only.
        snap_valid_q <= snap_take;
        if (snap_take) begin
          snap_q <= snap_d;
          snap_word_q <= ar_word + 10'd1;
        end
      end
    end
  end

  assign bvalid_o  = bvalid_q;
  assign bresp_o   = bresp_q;
  assign shadow_we_o    = shadow_we;
  assign shadow_word_o  = 7'(shadow_idx);
  assign shadow_wdata_o = shadow_wdata;
  assign shadow_wstrb_o = shadow_wstrb;
  assign rvalid_o  = rvalid_q;
  // A configuration word comes from the RAM's output register, the rest from rdata_q.
  assign rdata_o   = rsel_cfg_q ? shadow_rdata : rdata_q;
  assign rresp_o   = rresp_q;
  assign commit_o  = commit_q;
  assign restart_o = restart_q;
  assign load_o    = load_q;
  assign written_o = written_q;
  assign wd_timeout_o = wd_timeout_q;
  assign tuner_cmd_o = tuner_cmd_q;
  assign tuner_op_o = tuner_op_q;
  assign tuner_bin_o = tuner_bin_q;
  assign tuner_stiff_o = tuner_stiff_q;
  assign tuner_beta_o = tuner_beta_q;

`ifdef FORMAL
  // Properties, proved by induction (scripts/formal.sh), for any master:
  // BVALID with BRESP, and RVALID with RDATA and RRESP, hold until their
  // READY; no response and no READY in reset. (The channel stages'
  // own properties are in atmd_axil_skid.sv.)
  logic f_past_q, f_prev_b_q, f_prev_r_q;
  logic [1:0] f_prev_bresp_q, f_prev_rresp_q;
  logic [31:0] f_prev_rdata_q;
  initial f_past_q = 1'b0;
  always_ff @(posedge clk_i) begin
    f_past_q <= 1'b1;
    f_prev_b_q <= rst_ni && bvalid_q && !bready_i;
    f_prev_r_q <= rst_ni && rvalid_q && !rready_i;
    f_prev_bresp_q <= bresp_q;
    f_prev_rresp_q <= rresp_q;
    f_prev_rdata_q <= rdata_o;
  end
  always_comb begin
    if (f_past_q && rst_ni && f_prev_b_q) begin
      assert (bvalid_q);
      assert (bresp_q == f_prev_bresp_q);
    end
    if (f_past_q && rst_ni && f_prev_r_q) begin
      assert (rvalid_q);
      assert (rdata_o == f_prev_rdata_q);
      assert (rresp_q == f_prev_rresp_q);
    end
    if (!rst_ni) begin
      assert (!bvalid_q && !rvalid_q);
    end
  end
`endif

endmodule

`default_nettype wire
