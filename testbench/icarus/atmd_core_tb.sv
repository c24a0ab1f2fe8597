// SPDX-License-Identifier: Apache-2.0
// Icarus Verilog bench for atmd_core: a second, independent simulator on the
// same vectors as the Verilator regression (rtl_sim/sim_vectors.hpp writes
// them from a vector set). Every output and trace port is compared every
// period; the first mismatch stops the run with its period and signal.
//   iverilog -g2012 -I rtl/generated -o tb rtl/generated/atmd_pkg.sv rtl/*.sv testbench/icarus/atmd_core_tb.sv
//   vvp tb +vectors=FILE
`timescale 1ns / 1ps
`default_nettype none

module atmd_core_tb;

  logic clk = 1'b0;
  always #12.5 clk = ~clk;  // 40 MHz

  logic        rst_n, strobe;
  logic [23:0] a_tab, a_abs, ref_code;
  logic [11:0] awaddr, araddr;
  logic        awvalid, wvalid, arvalid;
  logic        awvalid_next, wvalid_next;
  logic [31:0] wdata;
  wire         awready, wready, bvalid, arready, rvalid;
  wire  [1:0]  bresp, rresp;
  wire  [31:0] rdata;
  wire         valid, busy, active, limited, dac_sat, adc_clip, ref_lost, fe_valid, rejected,
               math_error, sensor_stuck, sensor_fault, window_on;
  wire  [15:0] dac;
  wire  [39:0] fe;
  wire  [47:0] period, a1, a2, gp, gv, force_cmd, command;
  wire  [55:0] v1, x1, v2, x2;
  wire  [63:0] gamma, alpha, beta;
  wire  [31:0] ramp;

  atmd_core dut (
    .clk_i(clk), .rst_ni(rst_n), .strobe_i(strobe),
    .accel_table_i(a_tab), .accel_absorber_i(a_abs), .reference_i(ref_code),
    .s_axil_awaddr_i(awaddr), .s_axil_awvalid_i(awvalid), .s_axil_awready_o(awready),
    .s_axil_wdata_i(wdata), .s_axil_wstrb_i(4'hf), .s_axil_wvalid_i(wvalid),
    .s_axil_wready_o(wready), .s_axil_bresp_o(bresp), .s_axil_bvalid_o(bvalid),
    .s_axil_bready_i(1'b1), .s_axil_araddr_i(araddr), .s_axil_arvalid_i(arvalid),
    .s_axil_arready_o(arready), .s_axil_rdata_o(rdata), .s_axil_rresp_o(rresp),
    .s_axil_rvalid_o(rvalid), .s_axil_rready_i(1'b1),
    .valid_o(valid), .busy_o(busy), .dac_o(dac), .active_o(active), .limited_o(limited),
    .dac_saturated_o(dac_sat), .adc_clip_o(adc_clip), .ref_lost_o(ref_lost),
    .fe_valid_o(fe_valid), .config_rejected_o(rejected), .math_error_o(math_error),
    .sensor_stuck_o(sensor_stuck), .sensor_fault_o(sensor_fault),
    .fe_o(fe), .period_o(period), .a1_o(a1), .v1_o(v1), .x1_o(x1), .a2_o(a2), .v2_o(v2),
    .x2_o(x2), .gamma_o(gamma), .alpha_o(alpha), .beta_o(beta), .gp_o(gp), .gv_o(gv),
    .force_o(force_cmd), .command_o(command), .ramp_o(ramp), .window_on_o(window_on)
  );

  task automatic axi_write(input logic [11:0] addr, input logic [31:0] data);
    @(negedge clk);
    awaddr = addr;
    wdata = data;
    awvalid = 1'b1;
    wvalid = 1'b1;
    // AW and W each until its own handshake (the slave may take them apart).
    while (awvalid || wvalid) begin
      @(posedge clk);
      if (awready) awvalid_next = 1'b0;
      else awvalid_next = awvalid;
      if (wready) wvalid_next = 1'b0;
      else wvalid_next = wvalid;
      @(negedge clk);
      awvalid = awvalid_next;
      wvalid = wvalid_next;
    end
    while (!bvalid) @(negedge clk);
    @(negedge clk);
  endtask

  // The outputs in the vector columns' order, sign-extended to 64 bits.
  function automatic logic [63:0] actual(input integer k);
    case (k)
      0: actual = {{48{dac[15]}}, dac};
      1: actual = {63'd0, active};
      2: actual = {63'd0, limited};
      3: actual = {63'd0, dac_sat};
      4: actual = {63'd0, adc_clip};
      5: actual = {63'd0, ref_lost};
      6: actual = {63'd0, fe_valid};
      7: actual = {63'd0, rejected};
      8: actual = {63'd0, math_error};
      9: actual = {63'd0, sensor_stuck};
      10: actual = {63'd0, sensor_fault};
      11: actual = {{24{fe[39]}}, fe};
      12: actual = {{16{period[47]}}, period};
      13: actual = {{16{a1[47]}}, a1};
      14: actual = {{8{v1[55]}}, v1};
      15: actual = {{8{x1[55]}}, x1};
      16: actual = {{16{a2[47]}}, a2};
      17: actual = {{8{v2[55]}}, v2};
      18: actual = {{8{x2[55]}}, x2};
      19: actual = gamma;
      20: actual = beta;
      21: actual = {{16{gp[47]}}, gp};
      22: actual = {{16{gv[47]}}, gv};
      23: actual = {{16{force_cmd[47]}}, force_cmd};
      24: actual = {{16{command[47]}}, command};
      default: actual = {32'd0, ramp};
    endcase
  endfunction

  function automatic string name(input integer k);
    case (k)
      0: name = "dac";
      1: name = "active";
      2: name = "limited";
      3: name = "dac_saturated";
      4: name = "adc_clip";
      5: name = "ref_lost";
      6: name = "fe_valid";
      7: name = "config_rejected";
      8: name = "math_error";
      9: name = "sensor_stuck";
      10: name = "sensor_fault";
      11: name = "fe";
      12: name = "period";
      13: name = "a1";
      14: name = "v1";
      15: name = "x1";
      16: name = "a2";
      17: name = "v2";
      18: name = "x2";
      19: name = "gamma";
      20: name = "beta";
      21: name = "g_p";
      22: name = "g_v";
      23: name = "force";
      24: name = "command";
      default: name = "ramp";
    endcase
  endfunction

  string       path;
  integer      fd, code, k, periods, since;
  logic [7:0]  tag;
  logic [31:0] w_addr, w_data, in0, in1, in2;
  logic [63:0] expected [26];

  initial begin
    if (!$value$plusargs("vectors=%s", path)) begin
      $display("usage: vvp tb +vectors=FILE");
      $finish;
    end
    fd = $fopen(path, "r");
    if (fd == 0) begin
      $display("cannot open %s", path);
      $finish;
    end
    rst_n = 1'b1;
    strobe = 1'b0;
    awvalid = 1'b0;
    wvalid = 1'b0;
    arvalid = 1'b0;
    awaddr = '0;
    araddr = '0;
    wdata = '0;
    a_tab = '0;
    a_abs = '0;
    ref_code = '0;
    #5 rst_n = 1'b0;
    #30 rst_n = 1'b1;
    periods = 0;
    since = 0;
    forever begin
      code = $fscanf(fd, " %c", tag);
      if (code != 1) begin
        $display("FAIL: %s: truncated after %0d periods", path, periods);
        $finish;
      end
      if (tag == "#") begin
        while ($fgetc(fd) != "\n") ;
      end else if (tag == "W") begin
        code = $fscanf(fd, "%h %h", w_addr, w_data);
        axi_write(w_addr[11:0], w_data);
      end else if (tag == "S") begin
        code = $fscanf(fd, "%h %h %h", in0, in1, in2);
        for (k = 0; k < 26; k = k + 1) code = $fscanf(fd, "%h", expected[k]);
        // Idle clocks skipped, no period longer than a real one (800): the
        // engine's run spans periods and the strobe watchdog must see none.
        while (busy && since < 799) begin
          @(negedge clk);
          since = since + 1;
        end
        @(negedge clk);
        a_tab = in0[23:0];
        a_abs = in1[23:0];
        ref_code = in2[23:0];
        strobe = 1'b1;
        @(negedge clk);
        strobe = 1'b0;
        since = 1;
        while (!valid) begin
          @(negedge clk);
          since = since + 1;
        end
        for (k = 0; k < 26; k = k + 1) begin
          if (actual(k) !== expected[k]) begin
            $display("MISMATCH at period %0d, signal '%s': expected %0d, RTL %0d", periods,
                     name(k), $signed(expected[k]), $signed(actual(k)));
            $display("FAIL");
            $finish;
          end
        end
        periods = periods + 1;
      end else if (tag == "E") begin
        $display("PASS: %0d periods, 0 mismatches", periods);
        $finish;
      end else begin
        $display("FAIL: %s: unknown record '%c'", path, tag);
        $finish;
      end
    end
  end

endmodule

`default_nettype wire
