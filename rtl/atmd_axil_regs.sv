// AXI4-Lite slave with the core's register map (rtl/generated/atmd_regmap.svh,
// generated from hls/host/register_map.cpp): the shadow configuration, the
// CTRL command bits and the read-only status and trace registers.
//
// One write and one read in flight: AW and W are taken together, the
// response follows a clock later (OKAY, or SLVERR on an unmapped address);
// reads answer a clock after AR. Byte strobes apply to the configuration
// words; bits beyond a field's width are not stored and read as 0. Writes
// only reach the shadow: the core checks and applies it on COMMIT or LOAD.
`default_nettype none
`include "atmd_regmap_defines.svh"

module atmd_axil_regs (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  // AXI4-Lite slave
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
  // To the core
  output logic [`ATMD_CFG_BITS-1:0] shadow_o,
  output logic                      commit_o,   // CTRL pulses, one clock
  output logic                      restart_o,
  output logic                      load_o,
  // From the core
  input  logic [14:0]               status_i,
  input  logic [39:0]               fe_i,
  input  logic [47:0]               period_i,
  input  logic [47:0]               gp_i,
  input  logic [47:0]               gv_i,
  input  logic [63:0]               beta_i,
  input  logic [15:0]               cycles_i,
  input  logic [31:0]               periods_i
);

  `include "atmd_regmap.svh"

  localparam logic [1:0] RespOkay = 2'b00, RespSlvErr = 2'b10;

  logic [CfgBits-1:0] shadow_q;
  logic               bvalid_q, rvalid_q;
  logic [1:0]         bresp_q, rresp_q;
  logic [31:0]        rdata_q;
  logic               commit_q, restart_q, load_q;

  // Configuration word index of an address, and whether it is one.
  function automatic logic [9:0] cfg_word(input logic [11:2] word_addr);
    cfg_word = word_addr - RegConfigBase[11:2];
  endfunction
  function automatic logic is_cfg(input logic [11:0] addr);
    is_cfg = addr >= RegConfigBase && cfg_word(addr[11:2]) < CfgWords[9:0] && addr[1:0] == 2'b00;
  endfunction

  logic do_write, do_read;
  assign do_write = awvalid_i && wvalid_i && !bvalid_q;
  assign do_read  = arvalid_i && !rvalid_q;
  assign awready_o = do_write;
  assign wready_o  = do_write;
  assign arready_o = do_read;

  logic [31:0] wmask;
  always_comb begin
    for (int k = 0; k < 4; k++) wmask[8*k +: 8] = {8{wstrb_i[k]}};
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      shadow_q <= CfgReset;
      bvalid_q <= 1'b0;
      bresp_q <= RespOkay;
      commit_q <= 1'b0;
      restart_q <= 1'b0;
      load_q <= 1'b0;
    end else begin
      commit_q <= 1'b0;
      restart_q <= 1'b0;
      load_q <= 1'b0;
      if (bvalid_q && bready_i) bvalid_q <= 1'b0;
      if (do_write) begin
        bvalid_q <= 1'b1;
        bresp_q <= RespOkay;
        if (is_cfg(awaddr_i)) begin
          shadow_q[32*cfg_word(awaddr_i[11:2]) +: 32] <=
              (shadow_q[32*cfg_word(awaddr_i[11:2]) +: 32] & ~wmask) |
              (wdata_i & wmask & CfgMask[32*cfg_word(awaddr_i[11:2]) +: 32]);
        end else if (awaddr_i == RegCtrlAddr) begin
          commit_q <= wdata_i[0] && wstrb_i[0];
          restart_q <= wdata_i[1] && wstrb_i[0];
          load_q <= wdata_i[2] && wstrb_i[0];
        end else begin
          bresp_q <= RespSlvErr;
        end
      end
    end
  end

  logic [31:0] rd;
  logic        rd_ok;
  always_comb begin
    rd = 32'd0;
    rd_ok = 1'b1;
    if (is_cfg(araddr_i)) begin
      rd = shadow_q[32*cfg_word(araddr_i[11:2]) +: 32];
    end else begin
      case (araddr_i)
        RegIdAddr: rd = RegIdValue;
        RegVersionAddr: rd = RegmapVersion[31:0];
        RegCtrlAddr: rd = 32'd0;
        RegStatusAddr: rd = {17'd0, status_i};
        RegFeAddr: rd = fe_i[31:0];
        RegFeAddr + 12'h4: rd = {{24{fe_i[39]}}, fe_i[39:32]};
        RegPeriodAddr: rd = period_i[31:0];
        RegPeriodAddr + 12'h4: rd = {{16{period_i[47]}}, period_i[47:32]};
        RegGPAddr: rd = gp_i[31:0];
        RegGPAddr + 12'h4: rd = {{16{gp_i[47]}}, gp_i[47:32]};
        RegGVAddr: rd = gv_i[31:0];
        RegGVAddr + 12'h4: rd = {{16{gv_i[47]}}, gv_i[47:32]};
        RegBetaAddr: rd = beta_i[31:0];
        RegBetaAddr + 12'h4: rd = beta_i[63:32];
        RegEngineCyclesAddr: rd = {16'd0, cycles_i};
        RegPeriodsAddr: rd = periods_i;
        default: rd_ok = 1'b0;
      endcase
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rvalid_q <= 1'b0;
      rdata_q <= 32'd0;
      rresp_q <= RespOkay;
    end else begin
      if (rvalid_q && rready_i) rvalid_q <= 1'b0;
      if (do_read) begin
        rvalid_q <= 1'b1;
        rdata_q <= rd;
        rresp_q <= rd_ok ? RespOkay : RespSlvErr;
      end
    end
  end

  assign bvalid_o  = bvalid_q;
  assign bresp_o   = bresp_q;
  assign rvalid_o  = rvalid_q;
  assign rdata_o   = rdata_q;
  assign rresp_o   = rresp_q;
  assign shadow_o  = shadow_q;
  assign commit_o  = commit_q;
  assign restart_o = restart_q;
  assign load_o    = load_q;

endmodule

`default_nettype wire
