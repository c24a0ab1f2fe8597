// SPDX-License-Identifier: Apache-2.0
// The ATMD controller core, bit-exact to the HLS core (hls/atmd_core.hpp):
// per control period the ADC codes in, the DAC code, status and every trace
// signal out; configuration and status over AXI4-Lite.
//
//   strobe_i -> in_q (ADC codes held) -- one clock --> update:
//     atmd_sensor_monitor, atmd_reference_prefilter (four clocks, then
//       atmd_period_meter's sample step on its output; the meter's
//       configuration taken at the update); the meter's estimate as of
//       the last period (its arithmetic runs after a crossing) -+
//     atmd_fast_path (low-pass, integrators, feedback law,     |
//       window, output stage; started at the strobe, the window |
//       decision at the update), outputs registered at its done |
//   atmd_coefficient_engine: started on a new estimate, a COMMIT or a
//     RESTART; its set is swapped in whole kCoefficientLatency (12) periods
//     later, at an update (as the HLS model's countdown).
//   atmd_tuner (tuner_enable): a job per period after the update and the
//     fast path's done, in the HLS core's order (below: "Self-tuner"); its
//     slewed correction goes into the engine's run (corr_we_i).
//   atmd_axil_regs: the shadow configuration (RAM), CTRL, status and trace
//     reads; atmd_config_store: at a COMMIT or LOAD a pass over the shadow
//     checks its rules and stages it (the engine's fields into its input
//     banks, the rest into flops); a valid one is applied whole, at the
//     next update (COMMIT) or at once (LOAD). After reset the reset
//     configuration is written into the shadow and passed the same way
//     before the engine's first run (about 160 clocks).
//
// Timing: at the strobe the ADC codes are taken, the coefficient set is
// swapped and atmd_fast_path starts (its program runs on one multiplier).
// The sensor monitor, the prefilter's first stage, the meter's
// configuration and the window decision follow a clock later (the update),
// the meter's sample step four clocks after that (the prefilter's output,
// registered); a crossing's divisions then run on the slow path's
// multiplier and reciprocal (atmd_wide_unit), which the engine lends the
// meter at its next operation boundary (two loans of at most 55 and 62
// clocks, each after at most 48 of the engine's; the engine held).
// Every register-to-register path is one clock: no multicycle path. valid_o
// rises 171 clocks after the clock edge that samples strobe_i (the fast
// path's 170 and the output register). Strobe spacing: a set lands twelve
// periods after its request if the engine's run (at most its 9 000-clock
// budget; the longest measured 8 402) and the meter's loans in those
// periods (at most 6 crossings x 117 clocks) fit in them: 809 clocks in the
// worst case; at 800 (40 MHz, 50 kHz) any run up to 8 897 clocks. A set
// still running at its swap is not taken and is flagged (math_error).
`default_nettype none
`include "atmd_regmap_defines.svh"
`include "atmd_assert.svh"

module atmd_core #(
  // 1: strobe_i comes from another clock domain (an ADC's data-ready): two
  // synchronizing flops before its edge detector; the ADC codes are then
  // taken two clocks later than with 0 and must be stable until then.
  parameter bit StrobeSync = 1'b0,
  // 1: the trace ports (fe_o .. ramp_o) carry every sample's values, as
  // the bit-accuracy benches compare them. 0: they are tied to 0 and their
  // registers are not built (about 1 250 flops on Xilinx); fe, period, the
  // gains and beta stay readable over AXI4-Lite, and the DAC, the status
  // pins and every register read are the same bits.
  parameter bit TracePorts = 1'b1
) (
  input  logic               clk_i,
  input  logic               rst_ni,            // asynchronous assert; released
                                                // in the core (atmd_reset_sync)
  input  logic               strobe_i,          // a sample at each rising edge
  input  logic signed [23:0] accel_table_i,     // Q1.23 ADC codes, held
  input  logic signed [23:0] accel_absorber_i,  // until the strobe
  input  logic signed [23:0] reference_i,
  // AXI4-Lite slave (configuration, status)
  input  logic [11:0]        s_axil_awaddr_i,
  input  logic               s_axil_awvalid_i,
  output logic               s_axil_awready_o,
  input  logic [31:0]        s_axil_wdata_i,
  input  logic [3:0]         s_axil_wstrb_i,
  input  logic               s_axil_wvalid_i,
  output logic               s_axil_wready_o,
  output logic [1:0]         s_axil_bresp_o,
  output logic               s_axil_bvalid_o,
  input  logic               s_axil_bready_i,
  input  logic [11:0]        s_axil_araddr_i,
  input  logic               s_axil_arvalid_i,
  output logic               s_axil_arready_o,
  output logic [31:0]        s_axil_rdata_o,
  output logic [1:0]         s_axil_rresp_o,
  output logic               s_axil_rvalid_o,
  input  logic               s_axil_rready_i,
  // Sample port, registered, valid from valid_o until the next one
  output logic               valid_o,
  output logic               busy_o,            // a sample or the engine in progress
  output logic signed [15:0] dac_o,
  output logic               active_o,
  // Status flags
  output logic               limited_o,
  output logic               dac_saturated_o,
  output logic               adc_clip_o,
  output logic               ref_lost_o,
  output logic               fe_valid_o,
  output logic               config_rejected_o,
  output logic               math_error_o,
  output logic               sensor_stuck_o,    // an accelerometer code unchanged too long
  output logic               sensor_fault_o,    // clip or stuck (held): window closed
  // Trace (TracePorts = 1; 0 otherwise)
  output logic signed [39:0] fe_o,        // Q8.32 Hz
  output logic signed [47:0] period_o,    // Q16.32 samples
  output logic signed [47:0] a1_o,        // Q4.44
  output logic signed [55:0] v1_o,        // Q10.46
  output logic signed [55:0] x1_o,
  output logic signed [47:0] a2_o,
  output logic signed [55:0] v2_o,
  output logic signed [55:0] x2_o,
  output logic signed [63:0] gamma_o,     // Q20.44
  output logic signed [63:0] alpha_o,
  output logic signed [63:0] beta_o,
  output logic signed [47:0] gp_o,        // Q8.40
  output logic signed [47:0] gv_o,
  output logic signed [47:0] force_o,     // Q8.40 DAC FS
  output logic signed [47:0] command_o,
  output logic        [31:0] ramp_o,      // UQ1.31
  output logic               window_on_o
);


  // Every flop below resets from rst_n: rst_ni asserted asynchronously,
  // released synchronously.
  logic rst_n;
  atmd_reset_sync u_reset_sync (.clk_i, .rst_ni, .rst_no(rst_n));

  localparam logic [3:0] CoefficientLatency = atmd_pkg::CoefficientLatency;

  // ---------------------------------------------------------------------------
  // Registers and commands
  // ---------------------------------------------------------------------------
  logic [atmd_pkg::CfgBits-1:0] cfg;  // in force
  logic signed [39:0] staged_fa;      // the last pass's fa_hz
  logic               commit, restart, load, shadow_valid;
  logic               ctrl_restart_cmd, ctrl_load_cmd, load_start, load_now, load_wait_q;
  logic               init_done, pass_start, pass_busy, pass_done, pass_ok, boot_wait_q, eng_boot;
  logic               copy_start, copy_done, pass_answer;
  logic [atmd_pkg::CfgBits-1:0] eng_cfg;  // cfg, its engine branch bits as applied
  logic               resolve, cfg_apply;
  logic               shadow_we;
  logic         [6:0] shadow_word;
  logic        [31:0] shadow_wdata;
  logic         [3:0] shadow_wstrb;
  logic         [5:0] pass_reason;
  logic               ctrl_restart;   // CTRL's RESTART; restart also on a watchdog recovery
  logic               wd_recover;
  logic        [23:0] wd_timeout;
  logic               commit_pending_q;  // COMMIT taken, not yet applied: the shadow locked
  logic [5:0]         rule_reason, reason_q, reason_now;
  logic [atmd_pkg::CfgWords-1:0] written;       // shadow words written since the last COMMIT / LOAD
  logic               shadow_rules_ok, incomplete, clear_written;
  // The trace as the registers read it and the trace ports show it (TracePorts;
  // with 0, those no register read takes are unused and not built).
  /* verilator lint_off UNUSEDSIGNAL */
  logic signed [39:0] tr_fe_q;
  logic signed [47:0] tr_period_q;
  logic signed [47:0] tr_a1_q;
  logic signed [55:0] tr_v1_q;
  logic signed [55:0] tr_x1_q;
  logic signed [47:0] tr_a2_q;
  logic signed [55:0] tr_v2_q;
  logic signed [55:0] tr_x2_q;
  logic signed [63:0] tr_gamma_q;
  logic signed [63:0] tr_alpha_q;
  logic signed [63:0] tr_beta_q;
  logic signed [47:0] tr_gp_q;
  logic signed [47:0] tr_gv_q;
  logic signed [47:0] tr_force_q;
  logic signed [47:0] tr_command_q;
  logic        [31:0] tr_ramp_q;
  /* verilator lint_on UNUSEDSIGNAL */
  logic [atmd_pkg::StatusBits-1:0] status_word;
  logic [15:0]        engine_cycles;
  logic [31:0]        periods_q;
  // The tuner's job machine (below): its engine start, the job's frequency
  // and the updates since its period, the correction into the engine.
  logic               seq_start, seq_busy;
  logic signed [39:0] j_fe;
  /* verilator lint_off UNUSEDSIGNAL */
  logic        [31:0] lag;  // < 12 (CoreTunerJobLag): its low bits
  /* verilator lint_on UNUSEDSIGNAL */
  logic signed [63:0] eng_corr_s, eng_corr_b;
  logic               eng_corr_we, eng_corr_bad_q, eng_corr_final_q, eng_corr_operand;
  // Host commands to the tuner (atmd_axil_regs' TUNER_CTRL) and its status
  logic               hc_cmd, hc_busy, hc_rd_we;
  logic signed [63:0] tab_stiff, tab_beta;
  logic         [8:0] tun_bins;
  logic               tun_frozen;
  logic        [31:0] tun_updates, tun_reflexes, tun_looks;
  logic signed [63:0] tun_err_re, tun_err_im, tun_noise;
  logic         [2:0] hc_cmd_op;
  logic         [8:0] hc_bin;
  logic signed [63:0] hc_stiff, hc_beta;

  atmd_axil_regs u_regs (
    .clk_i, .rst_ni(rst_n),
    .awaddr_i(s_axil_awaddr_i), .awvalid_i(s_axil_awvalid_i), .awready_o(s_axil_awready_o),
    .wdata_i(s_axil_wdata_i), .wstrb_i(s_axil_wstrb_i), .wvalid_i(s_axil_wvalid_i),
    .wready_o(s_axil_wready_o), .bresp_o(s_axil_bresp_o), .bvalid_o(s_axil_bvalid_o),
    .bready_i(s_axil_bready_i), .araddr_i(s_axil_araddr_i), .arvalid_i(s_axil_arvalid_i),
    .arready_o(s_axil_arready_o), .rdata_o(s_axil_rdata_o), .rresp_o(s_axil_rresp_o),
    .rvalid_o(s_axil_rvalid_o), .rready_i(s_axil_rready_i),
    .shadow_we_o(shadow_we), .shadow_word_o(shadow_word), .shadow_wdata_o(shadow_wdata),
    .shadow_wstrb_o(shadow_wstrb), .init_done_o(init_done), .pass_busy_i(pass_busy),
    .pass_done_i(pass_answer),
    .commit_o(commit), .restart_o(ctrl_restart_cmd), .load_o(ctrl_load_cmd),
    .shadow_lock_i(commit || commit_pending_q), .status_i(status_word), .fe_i(tr_fe_q), .period_i(tr_period_q), .gp_i(tr_gp_q), .gv_i(tr_gv_q),
    .beta_i(tr_beta_q), .cycles_i(engine_cycles), .periods_i(periods_q), .overruns_i(overruns_q),
    .written_o(written), .clear_written_i(clear_written), .reason_i(reason_q),
    .wd_timeout_o(wd_timeout),
    .tuner_cmd_o(hc_cmd), .tuner_op_o(hc_cmd_op), .tuner_bin_o(hc_bin), .tuner_stiff_o(hc_stiff),
    .tuner_beta_o(hc_beta), .tuner_pend_i(hc_busy), .tuner_rd_we_i(hc_rd_we),
    .tuner_rd_stiff_i(tab_stiff), .tuner_rd_beta_i(tab_beta), .tuner_bins_i(tun_bins),
    .tuner_frozen_i(tun_frozen), .tuner_updates_i(tun_updates), .tuner_reflexes_i(tun_reflexes),
    .tuner_looks_i(tun_looks), .tuner_err_re_i(tun_err_re), .tuner_err_im_i(tun_err_im),
    .tuner_noise_i(tun_noise)
  );

  // The configuration store: the check pass at a COMMIT, a RESTART | LOAD
  // (whose restart waits for it) and after reset (the engine's first run
  // waits for it). No pass starts while one runs: atmd_axil_regs takes no
  // write during a pass or while a COMMIT's or LOAD's response waits for it.
  assign load_start = ctrl_restart_cmd && ctrl_load_cmd;
  assign ctrl_restart = ctrl_restart_cmd && !ctrl_load_cmd;
  // The copy pass puts a checked shadow in force: after reset and for a
  // valid LOAD before the engine's first run or the restart (which wait for
  // its done), for a COMMIT in the clocks after the update that applies it.
  assign pass_start = commit || load_start || init_done;
  assign copy_start = (boot_wait_q && pass_done) || (load_wait_q && pass_done && shadow_valid) ||
                      apply_commit;
  assign load_now = load_wait_q && ((pass_done && !shadow_valid) || copy_done);
  assign eng_boot = boot_wait_q && copy_done;
  // A LOAD's response waits for its restart; a COMMIT's for its check.
  assign pass_answer = load_wait_q ? load_now : pass_done;
  atmd_config_store u_config_store (
    .clk_i, .rst_ni(rst_n), .shadow_we_i(shadow_we), .shadow_word_i(shadow_word),
    .shadow_wdata_i(shadow_wdata), .shadow_wstrb_i(shadow_wstrb), .pass_start_i(pass_start),
    .busy_o(pass_busy), .done_o(pass_done), .ok_o(pass_ok), .reason_o(pass_reason),
    .apply_i(cfg_apply), .copy_start_i(copy_start), .copy_done_o(copy_done), .cfg_o(cfg),
    .eng_cfg_o(eng_cfg), .staged_fa_o(staged_fa),
    .eng_we_o(eng_cfg_we), .eng_word_o(eng_cfg_word), .eng_wdata_o(eng_cfg_wdata)
  );
  assign shadow_rules_ok = pass_ok;
  assign rule_reason = pass_reason;

  // The shadow may be applied: every range rule holds and no two-word
  // field has only one word written since the last COMMIT or LOAD.
  assign incomplete = |((written & atmd_pkg::CfgSplitLow) ^ ((written >> 1) & atmd_pkg::CfgSplitLow));
  assign shadow_valid = shadow_rules_ok && !incomplete;
  assign reason_now = shadow_valid ? 6'd0 : incomplete ? 6'd63 : rule_reason;
  // A pending COMMIT is resolved at the first update after its pass.
  assign resolve = update && commit_pending_q && !pass_busy;
  // The written-word record restarts when a COMMIT is resolved or a LOAD taken.
  assign clear_written = resolve || (restart && load);

  // ---------------------------------------------------------------------------
  // Sample timing
  // ---------------------------------------------------------------------------
  // The strobe: optionally synchronized, then its rising edge (a level
  // strobe held high starts one sample). An edge while a sample is in flight
  // is an overrun: counted (saturating) and flagged, the sample not taken.
  logic strobe_s, strobe_q, strobe_edge, strobe_take, strobe_pend_q, overrun, overrun_q;
  logic [15:0] overruns_q;
  if (StrobeSync) begin : g_strobe_sync
    logic [1:0] sync_q;
    always_ff @(posedge clk_i or negedge rst_n) begin
      if (!rst_n) sync_q <= 2'b00;
      else sync_q <= {sync_q[0], strobe_i};
    end
    assign strobe_s = sync_q[1];
  end else begin : g_strobe_direct
    assign strobe_s = strobe_i;
  end
  assign strobe_edge = strobe_s && !strobe_q;
  // An edge in a RESTART's own clock (CTRL, or a LOAD's) is taken in the
  // next clock, after the clear: neither dropped nor an overrun. (The edge
  // that recovers from the watchdog is the restart itself, not a sample.)
  assign strobe_take = strobe_edge || strobe_pend_q;

  // Strobe watchdog: armed by a sample, it trips when no sample has been
  // taken for WATCHDOG clocks (0: off). Tripped, it steps the DAC code to 0
  // (every 256 clocks by 1/64 of the code it held, at least 1; valid_o with
  // each step) and sets STATUS.strobe_watchdog (until a CTRL RESTART). The
  // first strobe edge after that restarts the datapath, as RESTART does,
  // instead of being taken: the core resumes from the safe state.
  logic        wd_armed_q, wd_trip_q, wd_seen_q, wd_step;
  logic [23:0] wd_count_q;
  logic [15:0] wd_dec_q;  // the step, |code at the trip| / 64, at least 1
  assign wd_recover = strobe_edge && wd_trip_q;
  assign restart = ctrl_restart || wd_recover || load_now;
  assign load = load_now;
  assign wd_step = wd_trip_q && wd_count_q[7:0] == 8'd0 && dac_o != 16'sd0;

  logic               busy_q;
  logic signed [23:0] acc_tab_q, acc_abs_q, ref_q;
  logic               update, update_q, meter_busy;

  // The update: the clock after the sample (the ADC codes registered).
  assign update = update_q && !restart;

  // ---------------------------------------------------------------------------
  // Sensor monitor
  // ---------------------------------------------------------------------------
  logic adc_clip, sensor_stuck, sensor_fault;

  atmd_sensor_monitor u_sensor_monitor (
    .clk_i, .rst_ni(rst_n), .clear_i(restart), .strobe_i(update), .table_i(acc_tab_q), .absorber_i(acc_abs_q),
    .stuck_periods_i(cfg[atmd_pkg::CfgSensorStuckPeriodsLsb +: 16]),
    .hold_periods_i(cfg[atmd_pkg::CfgSensorHoldPeriodsLsb +: 16]),
    .clip_o(adc_clip), .stuck_o(sensor_stuck), .fault_o(sensor_fault)
  );

  // ---------------------------------------------------------------------------
  // Reference prefilter and period meter
  // ---------------------------------------------------------------------------
  // The meter takes its configuration at the update and the filtered
  // reference at the prefilter's valid (four clocks later, within the
  // sample: busy_q and the meter's own busy_o cover them); its outputs, as
  // the fast path and the registers take them at the update, are the last
  // period's either way.
  logic signed [23:0] ref_filtered;
  logic               ref_valid;
  logic signed [39:0] meter_fe;
  logic signed [47:0] meter_period;
  logic               meter_valid, meter_lost, meter_updated, meter_math;

  atmd_reference_prefilter u_reference_prefilter (
    .clk_i, .rst_ni(rst_n), .clear_i(restart), .strobe_i(update), .ref_i(ref_q),
    .shift_i(cfg[atmd_pkg::CfgRefPrefilterShiftLsb +: 4]), .valid_o(ref_valid),
    .ref_o(ref_filtered)
  );

  // The shared unit's ports (atmd_wide_unit, below)
  logic               mtr_req, mtr_grant, mtr_start, mtr_recip;
  logic signed [63:0] mtr_a, mtr_b, mtr_bias;
  logic         [5:0] mtr_f;
  logic               eng_unit_start, eng_unit_recip, eng_op_wait;
  logic signed [63:0] eng_unit_a, eng_unit_b, eng_unit_bias;
  logic         [5:0] eng_unit_f;
  logic               unit_done, unit_bad, unit_clear;
  logic       [127:0] unit_p;
  logic signed [63:0] unit_y;

  atmd_period_meter u_period_meter (
    .clk_i, .rst_ni(rst_n), .clear_i(restart), .strobe_i(update), .ref_i(ref_filtered),
    .ref_valid_i(ref_valid), .hysteresis_i(cfg[atmd_pkg::CfgRefHysteresisLsb +: 24]),
    .average_i(cfg[atmd_pkg::CfgPeriodAverageLsb +: 4]),
    .timeout_i(cfg[atmd_pkg::CfgTimeoutSamplesLsb +: 32]),
    .period_min_i(cfg[atmd_pkg::CfgPeriodMinLsb +: 48]), .period_max_i(cfg[atmd_pkg::CfgPeriodMaxLsb +: 48]),
    .fs_i(cfg[atmd_pkg::CfgFsHzLsb +: 64]), .busy_o(meter_busy),
    .fe_o(meter_fe), .period_o(meter_period), .valid_o(meter_valid), .ref_lost_o(meter_lost),
    .updated_o(meter_updated), .math_error_o(meter_math),
    .unit_req_o(mtr_req), .unit_grant_i(mtr_grant), .unit_start_o(mtr_start),
    .unit_recip_o(mtr_recip), .unit_a_o(mtr_a), .unit_b_o(mtr_b), .unit_bias_o(mtr_bias),
    .unit_f_o(mtr_f), .unit_done_i(unit_done), .unit_p_i(unit_p), .unit_y_i(unit_y),
    .unit_bad_i(unit_bad)
  );

  // ---------------------------------------------------------------------------
  // Coefficient engine and the set in force
  // ---------------------------------------------------------------------------
  logic               eng_start, eng_busy, eng_clamped, eng_feasible, eng_math;
  logic               eng_cfg_we;
  logic         [6:0] eng_cfg_word;
  logic        [31:0] eng_cfg_wdata;
  logic signed [39:0] eng_fe_in, eng_fe, eng_b0, eng_a1, eng_a2;
  logic signed [47:0] eng_pole, eng_gain, eng_gp, eng_gv;
  logic signed [63:0] eng_gamma, eng_alpha, eng_beta;

  atmd_coefficient_engine u_engine (
    .clk_i, .rst_ni(rst_n), .start_i(eng_start), .fe_i(eng_fe_in), .cfg_i(eng_cfg),
    .cfg_we_i(eng_cfg_we), .cfg_word_i(eng_cfg_word), .cfg_wdata_i(eng_cfg_wdata),
    .cfg_swap_i(cfg_apply), .hold_i(mtr_grant || (eng_corr_operand && !eng_corr_final_q)),
    .op_wait_o(eng_op_wait), .corr_operand_o(eng_corr_operand),
    .unit_start_o(eng_unit_start), .unit_recip_o(eng_unit_recip), .unit_a_o(eng_unit_a),
    .unit_b_o(eng_unit_b), .unit_bias_o(eng_unit_bias), .unit_f_o(eng_unit_f),
    .unit_done_i(unit_done), .unit_p_i(unit_p), .unit_y_i(unit_y), .unit_bad_i(unit_bad),
    .busy_o(eng_busy), .cycles_o(engine_cycles),
    .fe_o(eng_fe), .b0_o(eng_b0), .a1_o(eng_a1), .a2_o(eng_a2), .pole_o(eng_pole),
    .gain_o(eng_gain), .gp_o(eng_gp), .gv_o(eng_gv), .gamma_o(eng_gamma), .alpha_o(eng_alpha),
    .beta_o(eng_beta), .clamped_o(eng_clamped), .feasible_o(eng_feasible),
    .math_error_o(eng_math),
    // The tuner's slewed correction (the job machine below)
    .corr_stiff_i(eng_corr_s), .corr_beta_i(eng_corr_b), .corr_we_i(eng_corr_we)
  );

  // ---------------------------------------------------------------------------
  // The slow path's multiplier and reciprocal, shared
  // ---------------------------------------------------------------------------
  // The meter borrows it for a crossing's arithmetic (its offset, then its
  // mean and frequency: at most 55 + 62 clocks), each time from the
  // engine's next operation boundary (at most a reciprocal, 48 clocks, in
  // flight) until it is done; the engine is held meanwhile, its clock count
  // with it, so its run and its cycles_o are the HLS model's. Its wall time
  // grows by the meter's: at most 6 crossings (2 samples apart) x 117 clocks
  // in a set's twelve periods (the strobe spacing this needs: above).
  assign mtr_grant = mtr_req && !eng_op_wait;
  // A restart abandons either user's operation; an engine start its own.
  assign unit_clear = restart || (eng_start && !mtr_grant);
  /* verilator lint_off PINCONNECTEMPTY */
  atmd_wide_unit u_wide_unit (
    .clk_i, .rst_ni(rst_n), .clear_i(unit_clear), .start_i(mtr_grant ? mtr_start : eng_unit_start),
    .recip_i(mtr_grant ? mtr_recip : eng_unit_recip), .a_i(mtr_grant ? mtr_a : eng_unit_a),
    .b_i(mtr_grant ? mtr_b : eng_unit_b), .bias_i(mtr_grant ? mtr_bias : eng_unit_bias),
    .f_i(mtr_grant ? mtr_f : eng_unit_f), .busy_o(), .done_o(unit_done), .p_o(unit_p),
    .y_o(unit_y), .bad_o(unit_bad)
  );
  /* verilator lint_on PINCONNECTEMPTY */

  // The set in force: loaded from the engine at a swap (a sample).
  logic signed [39:0] act_fe_q, act_b0_q, act_a1_q, act_a2_q;
  logic signed [47:0] act_pole_q, act_gain_q, act_gp_q, act_gv_q;
  logic signed [63:0] act_gamma_q, act_alpha_q, act_beta_q;
  logic               act_feasible_q, act_math_q, act_clamped_q;
  logic [3:0]         countdown_q;
  logic               boot_q, rejected_q, cancelled_q;

  logic               swap;

  // A set still being computed at its swap (strobes closer than the engine's
  // budget allows) is not taken; the old set stays, flagged.
  // While the output is on (ramp_nz_q: last period's ramp > 0), only a set
  // whose frequency is inside the stays-on window is taken; one outside is
  // dropped (the window's admit_o; hls: window_admits).
  logic late, late_q, admit, fp_admit, ramp_nz_q, sample;
  // A sample starts: the strobe taken (the fast path starts in this clock).
  assign sample = strobe_take && !busy_q && !meter_busy && !restart;
  assign admit = !ramp_nz_q || fp_admit;
  assign swap = sample && countdown_q == 4'd1 && !eng_busy && admit;
  assign late = sample && countdown_q == 4'd1 && eng_busy;  // flagged, admitted or not
  assign overrun = strobe_take && !sample && !restart;

  // Requests: a new estimate, a valid COMMIT (latched after this period's
  // outputs, as the HLS core's config_write), a RESTART, and the boot.
  logic apply_commit, request, load_valid;
  assign apply_commit = resolve && shadow_valid;
  assign request = update && (meter_updated || apply_commit);
  assign load_valid = load && shadow_valid;
  assign eng_start = eng_boot || restart || request || seq_start;
  // The staged configuration in force (the engine swaps its input bank at
  // the same edge, with its start).
  assign cfg_apply = apply_commit || (restart && load_valid) || eng_boot;

  always_comb begin
    if (eng_boot) eng_fe_in = cfg[atmd_pkg::CfgFaHzLsb +: 40];
    else if (restart) eng_fe_in = load_valid ? staged_fa : cfg[atmd_pkg::CfgFaHzLsb +: 40];
    else if (apply_commit) eng_fe_in = meter_valid ? meter_fe : act_fe_q;
    else if (request) eng_fe_in = meter_fe;
    else eng_fe_in = j_fe;  // the tuner's own request (seq_start)
  end

  // ---------------------------------------------------------------------------
  // Fast path
  // ---------------------------------------------------------------------------
  logic signed [15:0] fp_dac;
  logic               fp_limited, fp_dac_sat, fp_on;
  logic        [31:0] fp_ramp;
  logic signed [47:0] fp_force, fp_command, fp_a1, fp_a2;
  logic signed [55:0] fp_v1, fp_x1, fp_v2, fp_x2;

  logic fp_busy, fp_done, fp_taken;
  // A sample's results are taken only while it is in flight: a RESTART in
  // the clock before its done drops it (busy_q cleared), and its done must
  // not write the DAC after the RESTART has zeroed it.
  assign fp_taken = fp_done && busy_q;

  atmd_fast_path u_fast_path (
    .clk_i, .rst_ni(rst_n), .start_i(sample), .clear_i(restart || boot_q), .go_i(update),
    .a1_i(accel_table_i), .a2_i(accel_absorber_i),
    .b0_i(act_b0_q), .a1c_i(act_a1_q), .a2c_i(act_a2_q), .pole_i(act_pole_q), .gain_i(act_gain_q),
    .gp_i(act_gp_q), .gv_i(act_gv_q), .fe_meas_i(meter_fe),
    .feasible_i(act_feasible_q && cfg[atmd_pkg::CfgEnableLsb] && !sensor_fault),
    .fe_valid_i(meter_valid), .relative_i(cfg[atmd_pkg::CfgRelativeLsb]),
    .position_i(cfg[atmd_pkg::CfgPositionFeedbackLsb]),
    .window_lo_i(cfg[atmd_pkg::CfgWindowLoLsb +: 40]), .window_hi_i(cfg[atmd_pkg::CfgWindowHiLsb +: 40]),
    .window_edge_tol_i(cfg[atmd_pkg::CfgWindowEdgeTolLsb +: 40]),
    .window_hysteresis_i(cfg[atmd_pkg::CfgWindowHysteresisLsb +: 40]),
    .limit_i(cfg[atmd_pkg::CfgLimitLsb +: 48]), .ramp_step_i(cfg[atmd_pkg::CfgRampStepLsb +: 32]),
    .admit_fe_i(eng_fe), .admit_o(fp_admit), .busy_o(fp_busy), .done_o(fp_done),
    .dac_o(fp_dac), .limited_o(fp_limited), .dac_saturated_o(fp_dac_sat), .window_on_o(fp_on),
    .ramp_o(fp_ramp), .force_o(fp_force), .command_o(fp_command),
    .a_tab_o(fp_a1), .v_tab_o(fp_v1), .x_tab_o(fp_x1),
    .a_abs_o(fp_a2), .v_abs_o(fp_v2), .x_abs_o(fp_x2)
  );

  logic rejected_d;
  assign rejected_d = resolve ? !shadow_valid : rejected_q;

  // ---------------------------------------------------------------------------
  // State
  // ---------------------------------------------------------------------------
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      busy_q <= 1'b0;
      update_q <= 1'b0;
      strobe_q <= 1'b1;  // a strobe high at reset release is no edge
      strobe_pend_q <= 1'b0;
      overrun_q <= 1'b0;
      overruns_q <= '0;
      cancelled_q <= 1'b0;
      wd_armed_q <= 1'b0;
      wd_trip_q <= 1'b0;
      wd_seen_q <= 1'b0;
      wd_count_q <= '0;
      acc_tab_q <= '0;
      acc_abs_q <= '0;
      ref_q <= '0;
      boot_q <= 1'b1;
      boot_wait_q <= 1'b1;
      load_wait_q <= 1'b0;
      commit_pending_q <= 1'b0;
      rejected_q <= 1'b0;
      reason_q <= '0;
      countdown_q <= CoefficientLatency;
      periods_q <= '0;
      ramp_nz_q <= 1'b0;
      late_q <= 1'b0;
    end else begin
      boot_q <= 1'b0;
      update_q <= sample;
      if (eng_boot) boot_wait_q <= 1'b0;
      if (load_start) load_wait_q <= 1'b1;
      if (load_now) load_wait_q <= 1'b0;
      strobe_q <= strobe_s;
      strobe_pend_q <= strobe_take && restart && !wd_recover;
      if (overrun) begin
        overrun_q <= 1'b1;
        if (overruns_q != 16'hffff) overruns_q <= overruns_q + 16'd1;
      end
      if (commit) cancelled_q <= 1'b0;
      if (commit) commit_pending_q <= 1'b1;
      if (wd_count_q != 24'hffffff) wd_count_q <= wd_count_q + 24'd1;
      if (sample) begin
        wd_count_q <= '0;
        wd_armed_q <= 1'b1;
      end else if (wd_armed_q && !wd_trip_q && wd_timeout != '0 && wd_count_q >= wd_timeout) begin
        wd_trip_q <= 1'b1;
        wd_seen_q <= 1'b1;
        wd_count_q <= '0;
      end
      if (ctrl_restart || load_now) wd_seen_q <= 1'b0;  // a CTRL RESTART, with or without LOAD
      if (restart) begin
        wd_armed_q <= 1'b0;
        wd_trip_q <= 1'b0;
        busy_q <= 1'b0;  // a sample in flight is dropped
        overrun_q <= 1'b0;
        // A pending COMMIT dropped by a plain RESTART is reported; with
        // LOAD its shadow is the one the restart loads.
        if (commit_pending_q && !load) cancelled_q <= 1'b1;
        commit_pending_q <= 1'b0;
        countdown_q <= CoefficientLatency;
        rejected_q <= load && !shadow_valid;
        reason_q <= load ? reason_now : 6'd0;
        ramp_nz_q <= 1'b0;
      end else begin
        if (sample) begin
          busy_q <= 1'b1;
          late_q <= late;
          acc_tab_q <= accel_table_i;
          acc_abs_q <= accel_absorber_i;
          ref_q <= reference_i;
        end
        if (fp_taken) begin
          busy_q <= 1'b0;
          ramp_nz_q <= fp_ramp != 32'd0;
        end
        if (update) begin
          periods_q <= periods_q + 32'd1;
          if (resolve) begin
            commit_pending_q <= commit;  // a COMMIT in this very clock waits for the next
            reason_q <= reason_now;
          end
          rejected_q <= rejected_d;
          if (request) countdown_q <= CoefficientLatency;
          else if (countdown_q != 4'd0 && !late_q) countdown_q <= countdown_q - 4'd1;
        end
        // The tuner's request of a period `lag` updates ago (none with a
        // request since): the countdown it would have now.
        if (seq_start)
          countdown_q <= CoefficientLatency - 4'(lag) - (update ? 4'd1 : 4'd0);
      end
    end
  end

  // The set in force: the safe set (window off) after reset and RESTART,
  // until the first computed set lands.
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      act_fe_q <= atmd_pkg::CfgReset[atmd_pkg::CfgFaHzLsb +: 40];
      {act_b0_q, act_a1_q, act_a2_q} <= '0;
      {act_pole_q, act_gain_q, act_gp_q, act_gv_q} <= '0;
      {act_gamma_q, act_alpha_q, act_beta_q} <= '0;
      act_feasible_q <= 1'b0;
      act_clamped_q <= 1'b0;
      act_math_q <= 1'b0;
    end else if (restart) begin
      act_fe_q <= load_valid ? staged_fa : cfg[atmd_pkg::CfgFaHzLsb +: 40];
      {act_b0_q, act_a1_q, act_a2_q} <= '0;
      {act_pole_q, act_gain_q, act_gp_q, act_gv_q} <= '0;
      {act_gamma_q, act_alpha_q, act_beta_q} <= '0;
      act_feasible_q <= 1'b0;
      act_clamped_q <= 1'b0;
      act_math_q <= 1'b0;
    end else if (sample) begin
      // A swap loads the engine's set (a clock enable, no mux: the fast
      // path reads the coefficients from its third clock on, and the trace
      // below takes them at the update, both after this edge).
      if (swap) begin
        act_fe_q <= eng_fe;
        act_b0_q <= eng_b0;
        act_a1_q <= eng_a1;
        act_a2_q <= eng_a2;
        act_pole_q <= eng_pole;
        act_gain_q <= eng_gain;
        act_gp_q <= eng_gp;
        act_gv_q <= eng_gv;
        act_gamma_q <= eng_gamma;
        act_alpha_q <= eng_alpha;
        act_beta_q <= eng_beta;
        act_feasible_q <= eng_feasible;
        act_clamped_q <= eng_clamped;
        act_math_q <= eng_math || eng_corr_bad_q;
      end else begin
        act_math_q <= act_math_q | late;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // Self-tuner (atmd_tuner) and the correction it puts into each set
  // ---------------------------------------------------------------------------
  // The HLS core's tuner block (hls/atmd_core.hpp core_step, core_reset) in
  // its order, per period, as a job run after the fast path's done (it
  // needs the period's limited and ramp): C: a new estimate's slewed
  // correction; D: ++slew_periods; with tuner_enable, E: the settled test
  // on correction_at(fe), F: one TunerT::step (engaged && settled), G: the
  // tuner's own request (countdown 0, a valid estimate, target != applied
  // or an update); H: a COMMIT's configure and slewed correction. A RESTART
  // (or the boot) is core_reset's job: configure, applied =
  // correction_at(fa), slew_periods = 0. Jobs queue in the order they
  // happen (a FIFO of JobDepth: a long step, up to 750 clocks, runs past the
  // next strobe; the next jobs catch up). Requests made at the update (C,
  // H, RESTART) start the engine there as before; their correction is
  // written into the run when the job has it (corr_we: the engine's
  // program reads it only in the design gains; EngineCorrBeforeRead checks
  // it), a G request starts the engine when the job decides it, its
  // countdown as the HLS model's (12 less the updates since that period's).
  // eng_tag_q counts the engine's starts: a job writes to the run it
  // started only, and a G request is dropped if a later one has started
  // the engine (its slew still applies, as in the HLS order).
  localparam int JobDepth = 2;
  localparam int JobBits = 1 + 40 + 40 + 1 + 1 + 1 + 1 + 1 + 8 + 32 + 1;
  localparam int FpBits = 48 + 48 + 1 + 1;

  logic               tun_busy, tun_done, tun_updated, tun_corr_valid, tun_configure, tun_step;
  logic signed [63:0] tun_corr_s, tun_corr_b;
  logic signed [39:0] tun_corr_fe_q;
  /* verilator lint_off UNUSEDSIGNAL */
  logic        [15:0] tun_step_clocks;  // for a waveform
  /* verilator lint_on UNUSEDSIGNAL */
  logic               slw_settle, slw_slew, slw_busy, slw_done, slw_settled, slw_bad;
  logic signed [63:0] slw_s, slw_b;
  logic signed [39:0] slw_fe;

  // The tuner's configuration, taken from cfg when it is configured (cfg
  // changes at a COMMIT's copy, while the period's step may still run).
  logic               tc_enable_q, tc_relative_q;
  logic        [63:0] tc_phase_rate_q;
  logic signed [63:0] tc_fs_q, tc_inv_bin_q, tc_step_q, tc_noise_q, tc_max_step_q, tc_max_s_q;
  logic signed [63:0] tc_max_b_q, tc_reflex_q, tc_k2_q, tc_m2_q, tc_c2_q, tc_slew_q;
  logic signed [63:0] tc_shrink_q;
  logic signed [39:0] tc_lo_q, tc_hi_q, tc_tol_q, tc_qbin_q;
  logic        [15:0] tc_bins_q, tc_periods_q, tc_max_periods_q, tc_settle_q;
  logic        [31:0] tc_holdoff_q, tc_growth_q;
  logic               tc_load;

  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      {tc_enable_q, tc_relative_q, tc_phase_rate_q} <= '0;
      {tc_fs_q, tc_inv_bin_q, tc_step_q, tc_noise_q, tc_max_step_q, tc_max_s_q} <= '0;
      {tc_max_b_q, tc_reflex_q, tc_k2_q, tc_m2_q, tc_c2_q, tc_slew_q} <= '0;
      tc_shrink_q <= '0;
      {tc_lo_q, tc_hi_q, tc_tol_q, tc_qbin_q} <= '0;
      {tc_bins_q, tc_periods_q, tc_max_periods_q, tc_settle_q, tc_holdoff_q, tc_growth_q} <= '0;
    end else if (tc_load) begin
      tc_enable_q <= cfg[atmd_pkg::CfgTunerEnableLsb];
      tc_relative_q <= cfg[atmd_pkg::CfgRelativeLsb];
      tc_phase_rate_q <= cfg[atmd_pkg::CfgTunerPhaseRateLsb +: 64];
      tc_fs_q <= cfg[atmd_pkg::CfgFsHzLsb +: 64];
      tc_lo_q <= cfg[atmd_pkg::CfgWindowLoLsb +: 40];
      tc_hi_q <= cfg[atmd_pkg::CfgWindowHiLsb +: 40];
      tc_tol_q <= cfg[atmd_pkg::CfgWindowEdgeTolLsb +: 40];
      tc_qbin_q <= cfg[atmd_pkg::CfgTunerQuarterBinLsb +: 40];
      tc_inv_bin_q <= cfg[atmd_pkg::CfgTunerInvBinLsb +: 64];
      tc_bins_q <= cfg[atmd_pkg::CfgTunerBinsLsb +: 16];
      tc_periods_q <= cfg[atmd_pkg::CfgTunerPeriodsLsb +: 16];
      tc_max_periods_q <= cfg[atmd_pkg::CfgTunerMaxPeriodsLsb +: 16];
      tc_settle_q <= cfg[atmd_pkg::CfgTunerSettlePeriodsLsb +: 16];
      tc_holdoff_q <= cfg[atmd_pkg::CfgTunerHoldoffSamplesLsb +: 32];
      tc_step_q <= cfg[atmd_pkg::CfgTunerStepLsb +: 64];
      tc_noise_q <= cfg[atmd_pkg::CfgTunerNoiseC2Lsb +: 64];
      tc_shrink_q <= cfg[atmd_pkg::CfgTunerShrinkRatioLsb +: 64];
      tc_max_step_q <= cfg[atmd_pkg::CfgTunerMaxStepLsb +: 64];
      tc_max_s_q <= cfg[atmd_pkg::CfgTunerMaxSLsb +: 64];
      tc_max_b_q <= cfg[atmd_pkg::CfgTunerMaxBLsb +: 64];
      tc_reflex_q <= cfg[atmd_pkg::CfgTunerReflexBetaLsb +: 64];
      tc_growth_q <= cfg[atmd_pkg::CfgTunerGrowthLsb +: 32];
      tc_k2_q <= cfg[atmd_pkg::CfgK2NLsb +: 64];
      tc_m2_q <= cfg[atmd_pkg::CfgM2NLsb +: 64];
      tc_c2_q <= cfg[atmd_pkg::CfgC2NLsb +: 64];
      tc_slew_q <= cfg[atmd_pkg::CfgTunerSlewStepLsb +: 64];
    end
  end

  // Host access (atmd_axil_regs' TUNER_CTRL): one command at a time, taken
  // by the job machine between jobs (the tuner idle), in its order with them.
  logic               hc_pend_q;
  logic         [2:0] hc_op_q;  // atmd_pkg::TunerCmd*
  logic               hc_table_op;  // a bin read or load
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      hc_pend_q <= 1'b0;
      hc_op_q <= '0;
    end else if (hc_cmd && !hc_pend_q) begin
      hc_pend_q <= 1'b1;
      hc_op_q <= hc_cmd_op;
    end else if (hc_ack) begin
      hc_pend_q <= 1'b0;
    end
  end
  logic               hc_go, hc_ack;
  logic               tab_ack;

  // The tuner's controls, driven by the job machine below.
  logic t_freeze, t_unfreeze, t_reset, t_tab_we, t_tab_re;
  logic               t_engaged;
  logic signed [47:0] t_a1, t_a2;
  logic signed [39:0] t_fe;
  logic               t_limited, t_clamped;

  atmd_tuner u_tuner (
    .clk_i, .rst_ni(rst_n),
    .cfg_enable_i(tc_enable_q), .cfg_relative_i(tc_relative_q), .cfg_phase_rate_i(tc_phase_rate_q),
    .cfg_fs_hz_i(tc_fs_q), .cfg_window_lo_i(tc_lo_q), .cfg_window_hi_i(tc_hi_q),
    .cfg_window_edge_tol_i(tc_tol_q), .cfg_quarter_bin_i(tc_qbin_q), .cfg_inv_bin_i(tc_inv_bin_q),
    .cfg_bins_i(tc_bins_q), .cfg_periods_i(tc_periods_q), .cfg_max_periods_i(tc_max_periods_q),
    .cfg_settle_periods_i(tc_settle_q), .cfg_holdoff_samples_i(tc_holdoff_q),
    .cfg_step_i(tc_step_q), .cfg_noise_c2_i(tc_noise_q), .cfg_shrink_ratio_i(tc_shrink_q),
    .cfg_max_step_i(tc_max_step_q),
    .cfg_max_s_i(tc_max_s_q), .cfg_max_b_i(tc_max_b_q), .cfg_reflex_beta_i(tc_reflex_q),
    .cfg_growth_i(tc_growth_q), .cfg_k2_n_i(tc_k2_q), .cfg_m2_n_i(tc_m2_q), .cfg_c2_n_i(tc_c2_q),
    .configure_i(tun_configure), .freeze_i(t_freeze), .unfreeze_i(t_unfreeze),
    .reset_to_design_i(t_reset),
    .step_i(tun_step), .table_a_i(t_a1), .absorber_a_i(t_a2), .fe_i(t_fe), .engaged_i(t_engaged),
    .limited_i(t_limited), .beta_clamped_i(t_clamped),
    .busy_o(tun_busy), .done_o(tun_done), .updated_o(tun_updated), .step_clocks_o(tun_step_clocks),
    .corr_fe_i(tun_corr_fe_q), .corr_valid_o(tun_corr_valid), .corr_stiff_o(tun_corr_s),
    .corr_beta_o(tun_corr_b),
    .tab_we_i(t_tab_we), .tab_re_i(t_tab_re), .tab_bin_i(hc_bin), .tab_stiff_i(hc_stiff),
    .tab_beta_i(hc_beta), .tab_ack_o(tab_ack), .tab_stiff_o(tab_stiff), .tab_beta_o(tab_beta),
    .bins_o(tun_bins), .frozen_o(tun_frozen), .updates_o(tun_updates), .reflexes_o(tun_reflexes),
    .looks_o(tun_looks), .last_error_re_o(tun_err_re), .last_error_im_o(tun_err_im),
    .last_noise_o(tun_noise)
  );

  // The applied correction (st.applied), slew_periods (saturating at 13:
  // only min(., 13) is read) and the HLS model's countdown as the jobs see it.
  logic signed [63:0] app_s_q, app_b_q, tgt_s_q, tgt_b_q;
  logic         [3:0] sp_q, vcd_q;

  atmd_tuner_slew u_slew (
    .clk_i, .rst_ni(rst_n), .settle_i(slw_settle), .slew_i(slw_slew), .fe_i(slw_fe),
    .app_s_i(app_s_q), .app_b_i(app_b_q), .tgt_s_i(tun_corr_s), .tgt_b_i(tun_corr_b),
    .slew_step_i(tc_slew_q), .periods_i(sp_q), .busy_o(slw_busy), .done_o(slw_done),
    .settled_o(slw_settled), .app_s_o(slw_s), .app_b_o(slw_b), .bad_o(slw_bad)
  );

  // A job: queued at the update (a sample's, with what the update knows)
  // or at a RESTART or the boot (core_reset's); a sample's job gets its
  // fast path's results at its done (fp_ok). Two entries, a ring.
  // {reset, fe, fe for H, valid, C, H, engaged at the update, clamped,
  //  tag, period, host first | fp_ok, a1, a2, limited, full output}
  logic         [7:0] eng_tag_q;
  logic [JobBits-1:0] job_q [JobDepth];
  logic         [1:0] job_n_q;  // jobs queued
  logic               job_rd_q, job_wr_q, job_last_q;  // ring pointers; the last sample's slot
  logic               job_push, job_pop, job_reset_push;
  /* verilator lint_off UNUSEDSIGNAL */
  logic               job_overflow_q;  // read by CoreTunerJobsKeepUp
  /* verilator lint_on UNUSEDSIGNAL */
  logic [JobBits-1:0] job_in, job;
  logic [FpBits-1:0]  fp_q [JobDepth];
  logic               fp_ok_q [JobDepth];
  logic               j_hostfirst, j_reset, j_valid, j_c, j_h, j_eng_u, j_clamped, j_fp_ok;
  logic               j_limited, j_full;
  logic signed [39:0] j_hfe;
  logic signed [47:0] j_a1, j_a2;
  logic         [7:0] j_tag;
  logic        [31:0] j_period;
  logic               eng_start_rt, seq_corr_we, seq_bad, next_is_reset;

  assign job_reset_push = eng_boot || restart;
  always_comb begin
    if (job_reset_push)
      job_in = {1'b1, eng_fe_in, 40'd0, 1'b0, 1'b0, 1'b0, 1'b0, 1'b0, eng_tag_q + 8'd1, periods_q,
                hc_pend_q};
    else
      job_in = {1'b0, meter_fe, meter_valid ? meter_fe : act_fe_q, meter_valid, meter_updated,
                apply_commit, meter_valid && !meter_lost && !sensor_fault && act_feasible_q,
                act_clamped_q, eng_start ? eng_tag_q + 8'd1 : eng_tag_q, periods_q + 32'd1,
                hc_pend_q};
  end
  assign job_push = job_reset_push || update;
  assign job = job_q[job_rd_q];
  assign {j_reset, j_fe, j_hfe, j_valid, j_c, j_h, j_eng_u, j_clamped, j_tag, j_period,
          j_hostfirst} = job;
  assign j_fp_ok = fp_ok_q[job_rd_q];
  assign {j_a1, j_a2, j_limited, j_full} = fp_q[job_rd_q];
  assign next_is_reset = job_n_q == 2'd2 && job_q[!job_rd_q][JobBits-1];
  assign lag = periods_q - j_period;

  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      eng_tag_q <= '0;
      job_n_q <= '0;
      job_rd_q <= 1'b0;
      job_wr_q <= 1'b0;
      job_last_q <= 1'b0;
      job_overflow_q <= 1'b0;
      for (int i = 0; i < JobDepth; i++) begin
        job_q[i] <= '0;
        fp_q[i] <= '0;
        fp_ok_q[i] <= 1'b0;
      end
    end else begin
      if (eng_start) eng_tag_q <= eng_tag_q + 8'd1;
      if (job_pop) job_rd_q <= !job_rd_q;
      if (job_push) begin
        if (job_n_q == 2'(JobDepth) && !job_pop) begin
          job_overflow_q <= 1'b1;
        end else begin
          job_q[job_wr_q] <= job_in;
          fp_ok_q[job_wr_q] <= 1'b0;
          job_wr_q <= !job_wr_q;
          if (!job_reset_push) job_last_q <= job_wr_q;
        end
      end
      if (job_push && !job_pop && !(job_n_q == 2'(JobDepth))) job_n_q <= job_n_q + 2'd1;
      else if (job_pop && !job_push) job_n_q <= job_n_q - 2'd1;
      // The fast path's results into their period's job (a RESTART between
      // its update and its done drops both: no done is taken).
      if (fp_taken) begin
        fp_q[job_last_q] <= {fp_a1, fp_a2, fp_limited, fp_on && fp_ramp >= 32'h8000_0000};
        fp_ok_q[job_last_q] <= 1'b1;
      end
    end
  end

  // The job machine
  typedef enum logic [4:0] {
    JIdle, JStart, JCCorr, JCSlew, JInc, JECorr, JESettle, JWaitFp, JStep, JGCorr, JGSlew, JHLoad,
    JHConf,
    JHCorr, JHSlew, JEnd, JRWait, JRConf, JRCorr, JHost, JHostWait
  } job_e;
  job_e js_q;
  logic upd_q, greq_q, gbad_q;

  // The tuner's control strobes
  // The step once the period's fast path results are in (a RESTART that
  // dropped them: the job ends, the reset's job is next).
  assign tun_step = js_q == JWaitFp && j_fp_ok;
  assign t_engaged = j_full && j_eng_u && slw_settled;
  assign t_a1 = j_a1;
  assign t_a2 = j_a2;
  assign t_fe = j_fe;
  assign t_limited = j_limited;
  assign t_clamped = j_clamped;
  // configure: cfg into the tuner's flops, then the strobe once it is idle
  // (it may be recomputing its correction meanwhile).
  // (A COMMIT's copy into cfg runs after its update: pass_busy.)
  assign tc_load = (js_q == JHLoad && !pass_busy) || js_q == JRWait;
  assign tun_configure = (js_q == JHConf || js_q == JRConf) && !tun_busy;
  assign hc_go = js_q == JHost && !tun_busy;
  assign hc_table_op = hc_op_q == atmd_pkg::TunerCmdReadBin || hc_op_q == atmd_pkg::TunerCmdLoadBin;
  assign t_freeze = hc_go && hc_op_q == atmd_pkg::TunerCmdFreeze;
  assign t_unfreeze = hc_go && hc_op_q == atmd_pkg::TunerCmdUnfreeze;
  assign t_reset = hc_go && hc_op_q == atmd_pkg::TunerCmdResetToDesign;
  assign t_tab_re = hc_go && hc_op_q == atmd_pkg::TunerCmdReadBin;
  assign t_tab_we = hc_go && hc_op_q == atmd_pkg::TunerCmdLoadBin;
  // The table commands answer when the table has; the others at once.
  assign hc_ack = (hc_go && !hc_table_op) || (js_q == JHostWait && tab_ack);

  assign slw_settle = js_q == JECorr && tun_corr_valid;
  // G's condition: the target before the step (tgt_q) against applied
  logic gcond;
  assign gcond = vcd_q == 4'd0 && j_valid && (tgt_s_q != app_s_q || tgt_b_q != app_b_q || upd_q);
  assign slw_slew = ((js_q == JCCorr || js_q == JHCorr) && tun_corr_valid) ||
                    (js_q == JGCorr && tun_corr_valid && gcond);
  assign slw_fe = j_fe;
  // The G request's start: no later start since that period's update, and
  // none in this clock (which would be later still).
  assign eng_start_rt = eng_boot || restart || request;
  assign seq_start = js_q == JEnd && greq_q && !j_h && j_tag == eng_tag_q && !eng_start_rt;
  assign seq_corr_we = ((js_q == JCSlew || js_q == JHSlew) && slw_done && j_tag == eng_tag_q) ||
                       (js_q == JRCorr && tun_corr_valid && j_tag == eng_tag_q);
  assign seq_bad = (js_q == JRCorr) ? 1'b0 : slw_bad;
  assign job_pop = (js_q == JEnd) || (js_q == JRCorr && tun_corr_valid);

  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      js_q <= JIdle;
      tun_corr_fe_q <= '0;
      {app_s_q, app_b_q, tgt_s_q, tgt_b_q} <= '0;
      sp_q <= '0;
      vcd_q <= CoefficientLatency;
      upd_q <= 1'b0;
      greq_q <= 1'b0;
      gbad_q <= 1'b0;
    end else begin
      case (js_q)
        JIdle: begin
          // A host command taken before the job at the head was queued goes first.
          if (hc_pend_q && (job_n_q == 2'd0 || j_hostfirst)) js_q <= JHost;
          else if (job_n_q != 2'd0) js_q <= j_reset ? JRWait : JStart;
        end
        JStart: begin
          if (vcd_q != 4'd0) vcd_q <= vcd_q - 4'd1;
          greq_q <= 1'b0;
          tun_corr_fe_q <= j_fe;
          js_q <= j_c ? JCCorr : JInc;
        end
        JCCorr: if (tun_corr_valid) js_q <= JCSlew;
        JCSlew: if (slw_done) begin
          app_s_q <= slw_s;  // kept by the block when the distance saturates
          app_b_q <= slw_b;
          sp_q <= '0;
          vcd_q <= CoefficientLatency;
          js_q <= JInc;
        end
        JInc: begin
          if (sp_q != 4'd13) sp_q <= sp_q + 4'd1;
          js_q <= tc_enable_q ? JECorr : (j_h ? JHLoad : JEnd);
        end
        JECorr: if (tun_corr_valid) begin
          tgt_s_q <= tun_corr_s;
          tgt_b_q <= tun_corr_b;
          js_q <= JESettle;
        end
        JESettle: if (slw_done) js_q <= JWaitFp;
        JWaitFp: begin
          if (j_fp_ok) js_q <= JStep;
          else if (next_is_reset) js_q <= JEnd;
        end
        JStep: if (tun_done) begin
          upd_q <= tun_updated;
          js_q <= JGCorr;
        end
        JGCorr: begin
          if (!gcond) js_q <= j_h ? JHLoad : JEnd;
          else if (tun_corr_valid) js_q <= JGSlew;
        end
        JGSlew: if (slw_done) begin
          app_s_q <= slw_s;
          app_b_q <= slw_b;
          sp_q <= '0;
          vcd_q <= CoefficientLatency;
          greq_q <= 1'b1;
          gbad_q <= slw_bad;
          js_q <= j_h ? JHLoad : JEnd;
        end
        JHLoad: if (!pass_busy) js_q <= JHConf;
        JHConf: if (!tun_busy) begin
          tun_corr_fe_q <= j_hfe;
          js_q <= JHCorr;
        end
        JHCorr: if (tun_corr_valid) js_q <= JHSlew;
        JHSlew: if (slw_done) begin
          app_s_q <= slw_s;
          app_b_q <= slw_b;
          sp_q <= '0;
          vcd_q <= CoefficientLatency;
          js_q <= JEnd;
        end
        JEnd: js_q <= JIdle;
        JRWait: js_q <= JRConf;
        JRConf: if (!tun_busy) begin
          tun_corr_fe_q <= j_fe;
          js_q <= JRCorr;
        end
        JRCorr: if (tun_corr_valid) begin
          app_s_q <= tun_corr_s;
          app_b_q <= tun_corr_b;
          sp_q <= '0;
          vcd_q <= CoefficientLatency;
          js_q <= JIdle;
        end
        JHost: if (!tun_busy) js_q <= hc_table_op ? JHostWait : JIdle;
        JHostWait: if (tab_ack) js_q <= JIdle;
        default: js_q <= JIdle;
      endcase
    end
  end

  assign seq_busy = js_q != JIdle || job_n_q != 2'd0 || hc_pend_q || tun_busy || slw_busy;
  assign hc_busy = hc_pend_q;
  assign hc_rd_we = js_q == JHostWait && tab_ack && hc_op_q == atmd_pkg::TunerCmdReadBin;

  // The correction into the engine: at a start (replaced later for a start
  // at the update) and at a job's write.
  assign eng_corr_we = seq_corr_we;
  always_comb begin
    if (js_q == JRCorr) begin
      eng_corr_s = tun_corr_s;
      eng_corr_b = tun_corr_b;
    end else if (js_q == JCSlew || js_q == JHSlew) begin
      eng_corr_s = slw_s;
      eng_corr_b = slw_b;
    end else begin
      eng_corr_s = app_s_q;
      eng_corr_b = app_b_q;
    end
  end
  // The slew's math error goes with the run it wrote to (pending.math_error).
  // A run started at the update holds at its first correction operand
  // until its job's last write (C without H, H, the reset's): final.
  logic seq_corr_final;
  assign seq_corr_final = seq_corr_we && (js_q == JHSlew || js_q == JRCorr || !j_h);
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      eng_corr_bad_q <= 1'b0;
      eng_corr_final_q <= 1'b0;
    end else if (eng_start_rt) begin
      eng_corr_bad_q <= 1'b0;
      eng_corr_final_q <= 1'b0;
    end else if (seq_start) begin
      eng_corr_bad_q <= gbad_q;
      eng_corr_final_q <= 1'b1;
    end else if (seq_corr_we) begin
      eng_corr_bad_q <= seq_bad;
      if (seq_corr_final) eng_corr_final_q <= 1'b1;
    end
  end

  // Outputs, registered at the update.
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) begin
      valid_o <= 1'b0;
      dac_o <= '0;
      active_o <= 1'b0;
      limited_o <= 1'b0;
      dac_saturated_o <= 1'b0;
      adc_clip_o <= 1'b0;
      ref_lost_o <= 1'b0;
      fe_valid_o <= 1'b0;
      config_rejected_o <= 1'b0;
      math_error_o <= 1'b0;
      sensor_stuck_o <= 1'b0;
      sensor_fault_o <= 1'b0;
      tr_fe_q <= '0;
      tr_period_q <= '0;
      {tr_a1_q, tr_a2_q} <= '0;
      {tr_v1_q, tr_x1_q, tr_v2_q, tr_x2_q} <= '0;
      {tr_gamma_q, tr_alpha_q, tr_beta_q} <= '0;
      {tr_gp_q, tr_gv_q, tr_force_q, tr_command_q} <= '0;
      tr_ramp_q <= '0;
      window_on_o <= 1'b0;
    end else if (restart) begin
      // RESTART: the DAC to 0 at once (not at the next sample).
      valid_o <= 1'b0;
      dac_o <= '0;
      active_o <= 1'b0;
    end else if (wd_trip_q) begin
      // Strobes stopped: the DAC stepped to 0 (a sample in flight finishes
      // first; its outputs are not taken).
      valid_o <= wd_step;
      if (wd_step) begin
        if (dac_o > 16'sd0) dac_o <= (dac_o > $signed(wd_dec_q)) ? dac_o - $signed(wd_dec_q) : '0;
        else dac_o <= (-dac_o > $signed(wd_dec_q)) ? dac_o + $signed(wd_dec_q) : '0;
      end
      active_o <= 1'b0;
    end else begin
      valid_o <= fp_taken;
      // The fast path's outputs at its done, the rest at the update.
      if (fp_taken) begin
        dac_o <= fp_dac;
        active_o <= fp_ramp != 32'd0;
        limited_o <= fp_limited;
        dac_saturated_o <= fp_dac_sat;
        tr_a1_q <= fp_a1;
        tr_v1_q <= fp_v1;
        tr_x1_q <= fp_x1;
        tr_a2_q <= fp_a2;
        tr_v2_q <= fp_v2;
        tr_x2_q <= fp_x2;
        tr_force_q <= fp_force;
        tr_command_q <= fp_command;
        tr_ramp_q <= fp_ramp;
        window_on_o <= fp_on;
      end
      if (update) begin
        adc_clip_o <= adc_clip;
        ref_lost_o <= meter_lost;
        fe_valid_o <= meter_valid;
        config_rejected_o <= rejected_d;
        math_error_o <= act_math_q || meter_math;
        sensor_stuck_o <= sensor_stuck;
        sensor_fault_o <= sensor_fault;
        tr_fe_q <= meter_fe;
        tr_period_q <= meter_period;
        tr_gamma_q <= act_gamma_q;
        tr_alpha_q <= act_alpha_q;
        tr_beta_q <= act_beta_q;
        tr_gp_q <= act_gp_q;
        tr_gv_q <= act_gv_q;
      end
    end
  end

  // The trace ports: the registers, or 0 (TracePorts = 0: those that no
  // register read takes are then not built).
  if (TracePorts) begin : g_trace_ports
    assign fe_o = tr_fe_q;
    assign period_o = tr_period_q;
    assign a1_o = tr_a1_q;
    assign v1_o = tr_v1_q;
    assign x1_o = tr_x1_q;
    assign a2_o = tr_a2_q;
    assign v2_o = tr_v2_q;
    assign x2_o = tr_x2_q;
    assign gamma_o = tr_gamma_q;
    assign alpha_o = tr_alpha_q;
    assign beta_o = tr_beta_q;
    assign gp_o = tr_gp_q;
    assign gv_o = tr_gv_q;
    assign force_o = tr_force_q;
    assign command_o = tr_command_q;
    assign ramp_o = tr_ramp_q;
  end else begin : g_no_trace_ports
    assign fe_o = '0;
    assign period_o = '0;
    assign a1_o = '0;
    assign v1_o = '0;
    assign x1_o = '0;
    assign a2_o = '0;
    assign v2_o = '0;
    assign x2_o = '0;
    assign gamma_o = '0;
    assign alpha_o = '0;
    assign beta_o = '0;
    assign gp_o = '0;
    assign gv_o = '0;
    assign force_o = '0;
    assign command_o = '0;
    assign ramp_o = '0;
  end

  // Idle (busy_o low, AXI quiet): clocks change no state; benches skip them.
  // Besides these, only the watchdog's clock count changes on an idle clock.
  assign busy_o = busy_q || update_q || eng_busy || boot_q || fp_busy || meter_busy ||
                  boot_wait_q || load_wait_q || pass_busy || pass_done || copy_done || seq_busy ||
                  (wd_trip_q && dac_o != 16'sd0);

  // The watchdog's step, from the code held when it trips.
  logic [15:0] dac_mag;
  assign dac_mag = dac_o[15] ? -dac_o : dac_o;
  always_ff @(posedge clk_i) begin
    if (!wd_trip_q) wd_dec_q <= (dac_mag >> 6) == 16'd0 ? 16'd1 : dac_mag >> 6;
  end

  // STATUS, each bit at its place in the generated list (atmd_pkg::Status*).
  always_comb begin
    status_word = '0;
    status_word[atmd_pkg::StatusActive] = active_o;
    status_word[atmd_pkg::StatusLimited] = limited_o;
    status_word[atmd_pkg::StatusDacSaturated] = dac_saturated_o;
    status_word[atmd_pkg::StatusAdcClip] = adc_clip_o;
    status_word[atmd_pkg::StatusRefLost] = ref_lost_o;
    status_word[atmd_pkg::StatusFeValid] = fe_valid_o;
    status_word[atmd_pkg::StatusConfigRejected] = config_rejected_o;
    status_word[atmd_pkg::StatusMathError] = math_error_o;
    status_word[atmd_pkg::StatusWindowOn] = window_on_o;
    status_word[atmd_pkg::StatusEngineBusy] = eng_busy;
    status_word[atmd_pkg::StatusCommitPending] = commit_pending_q;
    status_word[atmd_pkg::StatusSwapPending] = countdown_q != 4'd0;
    status_word[atmd_pkg::StatusBetaClamped] = act_clamped_q;
    status_word[atmd_pkg::StatusSensorStuck] = sensor_stuck_o;
    status_word[atmd_pkg::StatusSensorFault] = sensor_fault_o;
    status_word[atmd_pkg::StatusStrobeOverrun] = overrun_q;
    status_word[atmd_pkg::StatusCommitCancelled] = cancelled_q;
    status_word[atmd_pkg::StatusStrobeWatchdog] = wd_seen_q;
  end

  // ---------------------------------------------------------------------------
  // Assertions (simulation only: atmd_assert.svh), on the synchronized reset
  // ---------------------------------------------------------------------------
  // The set in force changes only at a period boundary, whole: a swap is a sample.
  `ATMD_ASSERT(CoreSwapAtSample, swap |-> sample, clk_i, rst_n)
  // A set still being computed is never taken (it is flagged late instead).
  `ATMD_ASSERT(CoreSwapEngineIdle, swap |-> !eng_busy, clk_i, rst_n)
  // Observed on the registers: the coefficients the fast path reads change
  // only at a sample with the engine idle, or at a RESTART (the safe set).
  `ATMD_ASSERT(CoreSetChangesAtSample,
               !$stable({act_fe_q, act_b0_q, act_a1_q, act_a2_q, act_pole_q, act_gain_q, act_gp_q,
                         act_gv_q, act_gamma_q, act_alpha_q, act_beta_q, act_feasible_q,
                         act_clamped_q}) |-> $past(restart || (sample && !eng_busy)),
               clk_i, rst_n)
  // The configuration in force changes only in the copy after a valid COMMIT's
  // update, or before a valid LOAD's restart or the engine's first run (or
  // by its reset: Verilator samples $stable's past value before the reset).
`ifdef ATMD_ASSERT_ON
  logic asrt_in_reset_q;  // the clock after reset
  always_ff @(posedge clk_i or negedge rst_n) begin
    if (!rst_n) asrt_in_reset_q <= 1'b1;
    else asrt_in_reset_q <= 1'b0;
  end
`endif
  `ATMD_ASSERT(CoreCfgChangesInCopy, !$stable(cfg) |-> ($past(pass_busy) || asrt_in_reset_q),
               clk_i, rst_n)
  `ATMD_ASSERT(CoreCopyAfterValidCheck, copy_start |-> (boot_wait_q || shadow_valid), clk_i, rst_n)
  // A COMMIT or LOAD applies the result of a finished pass over the shadow as it is.
  `ATMD_ASSERT(CoreApplyAfterPass, cfg_apply |-> !pass_busy, clk_i, rst_n)
  // A sample starts the fast path only when it is idle (its program would restart mid-period).
  `ATMD_ASSERT(CoreFastPathStartIdle, sample |-> !fp_busy, clk_i, rst_n)
  // valid_o marks new outputs: a fast path's done or a watchdog step, nothing else.
  `ATMD_ASSERT(CoreValidFromDoneOrStep, valid_o |-> $past(fp_taken || wd_step), clk_i, rst_n)
  // The swap countdown never underflows (0 - 1 would be a swap fifteen periods late)
  // nor passes its start.
  // The tuner's jobs keep up: none is lost, a G request's period is recent.
  `ATMD_ASSERT(CoreTunerJobsKeepUp, !job_overflow_q, clk_i, rst_n)
  `ATMD_ASSERT(CoreTunerJobLag, seq_start |-> lag < 32'd11, clk_i, rst_n)
  `ATMD_ASSERT(CoreCountdownInRange, countdown_q <= CoefficientLatency, clk_i, rst_n)
  // (or a tuner's request from a period before: 12 less the updates since)
  `ATMD_ASSERT(CoreCountdownHoldsAtZero,
               $past(countdown_q) == 4'd0 |-> (countdown_q == 4'd0 || countdown_q == CoefficientLatency ||
                                               $past(seq_start)),
               clk_i, rst_n)
  // The sample port and the busy flag are never X (a 4-state simulator's check).
  `ATMD_ASSERT_KNOWN(CoreValidKnown, valid_o, clk_i, rst_n)
  `ATMD_ASSERT_KNOWN(CoreBusyKnown, busy_o, clk_i, rst_n)

endmodule

`default_nettype wire
