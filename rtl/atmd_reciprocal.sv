// Fixed-point reciprocal, bit-exact to hls/reciprocal.hpp (combinational;
// the period meter and the coefficient engine use it a few times per new
// estimate, so a later version may iterate it over cycles).
//
//   x (W bits, F fraction bits) > 0 = m 2^e, m in [1, 2) rounded to Q1.39
//   y0 = seed[m[38:33]]                       Q1.15 table (64 entries)
//   3 x { e = round_half_up(2 - m y, Q3.60); y = round_half_up(y e, Q2.60) }
//   r = round_half_up(y, Q1.40)
//   1/x = r 2^(2F - k - 40), rounded half up; saturated to max, bad_o set
// x <= 0 gives the largest value and bad_o.
`default_nettype none

module atmd_reciprocal #(
  parameter int W = 64,
  parameter int F = 44
) (
  input  logic signed [W-1:0] x_i,
  output logic signed [W-1:0] y_o,
  output logic                bad_o
);

  localparam logic [W-1:0] Max = {1'b0, {(W - 1){1'b1}}};

  localparam int WideW = 128;

  // Seeds round(2^15 * 128 / (129 + 2 i)), the HLS model's table (generated
  // from the same formula; Yosys 0.23 reads neither constant functions with
  // return nor literal-width casts, hence the case table).
  function automatic logic [15:0] seed(input logic [5:0] i);
    case (i)
      6'd0: seed = 16'd32514;
      6'd1: seed = 16'd32018;
      6'd2: seed = 16'd31536;
      6'd3: seed = 16'd31069;
      6'd4: seed = 16'd30615;
      6'd5: seed = 16'd30175;
      6'd6: seed = 16'd29747;
      6'd7: seed = 16'd29331;
      6'd8: seed = 16'd28926;
      6'd9: seed = 16'd28533;
      6'd10: seed = 16'd28150;
      6'd11: seed = 16'd27777;
      6'd12: seed = 16'd27414;
      6'd13: seed = 16'd27060;
      6'd14: seed = 16'd26715;
      6'd15: seed = 16'd26379;
      6'd16: seed = 16'd26052;
      6'd17: seed = 16'd25732;
      6'd18: seed = 16'd25420;
      6'd19: seed = 16'd25116;
      6'd20: seed = 16'd24818;
      6'd21: seed = 16'd24528;
      6'd22: seed = 16'd24245;
      6'd23: seed = 16'd23967;
      6'd24: seed = 16'd23697;
      6'd25: seed = 16'd23432;
      6'd26: seed = 16'd23173;
      6'd27: seed = 16'd22920;
      6'd28: seed = 16'd22672;
      6'd29: seed = 16'd22429;
      6'd30: seed = 16'd22192;
      6'd31: seed = 16'd21960;
      6'd32: seed = 16'd21732;
      6'd33: seed = 16'd21509;
      6'd34: seed = 16'd21291;
      6'd35: seed = 16'd21077;
      6'd36: seed = 16'd20867;
      6'd37: seed = 16'd20662;
      6'd38: seed = 16'd20460;
      6'd39: seed = 16'd20262;
      6'd40: seed = 16'd20068;
      6'd41: seed = 16'd19878;
      6'd42: seed = 16'd19692;
      6'd43: seed = 16'd19508;
      6'd44: seed = 16'd19329;
      6'd45: seed = 16'd19152;
      6'd46: seed = 16'd18979;
      6'd47: seed = 16'd18809;
      6'd48: seed = 16'd18641;
      6'd49: seed = 16'd18477;
      6'd50: seed = 16'd18316;
      6'd51: seed = 16'd18157;
      6'd52: seed = 16'd18001;
      6'd53: seed = 16'd17848;
      6'd54: seed = 16'd17697;
      6'd55: seed = 16'd17549;
      6'd56: seed = 16'd17404;
      6'd57: seed = 16'd17261;
      6'd58: seed = 16'd17120;
      6'd59: seed = 16'd16981;
      6'd60: seed = 16'd16845;
      6'd61: seed = 16'd16710;
      6'd62: seed = 16'd16578;
      6'd63: seed = 16'd16448;
      default: seed = 16'd0;
    endcase
  endfunction

  logic [6:0]   k;          // leading-one position
  logic [40:0]  m_round;    // mantissa Q1.39 after rounding (41 b: catches a carry to 2.0)
  logic [39:0]  m;
  logic [6:0]   k_adj;
  logic [61:0]  y0, y1, y2, y3;  // Q2.60
  logic [40:0]  r;               // Q1.40
  logic signed [9:0] sh;
  logic [W-1:0] mag;
  logic [WideW-1:0] shifted;

  // One Newton step y (2 - m y) with the HLS model's two roundings.
  function automatic logic [61:0] newton(input logic [39:0] mm, input logic [61:0] y);
    // e_r's top bits are zero by construction (e ~ 1): only [62:0] is used.
    /* verilator lint_off UNUSEDSIGNAL */
    logic [WideW-1:0] my, e_exact, e_r, ye, ye_r;
    /* verilator lint_on UNUSEDSIGNAL */
    logic [WideW-1:0] mm_w, y_w;
    mm_w = {{(WideW - 40){1'b0}}, mm};
    y_w = {{(WideW - 62){1'b0}}, y};
    my = mm_w * y_w;                                        // Q3.99
    e_exact = ({{(WideW - 1){1'b0}}, 1'b1} << 100) - my;    // 2 - m y (positive here)
    e_r = (e_exact + ({{(WideW - 1){1'b0}}, 1'b1} << 38)) >> 39;  // Q3.60, round half up
    ye = y_w * {{(WideW - 63){1'b0}}, e_r[62:0]};           // Q5.120 (e: Q3.60)
    ye_r = (ye + ({{(WideW - 1){1'b0}}, 1'b1} << 59)) >> 60;  // Q2.60, round half up
    newton = ye_r[61:0];
  endfunction

  localparam logic [WideW-1:0] One = {{(WideW - 1){1'b0}}, 1'b1};

  localparam logic signed [9:0] TwoF = 10'(2 * F);

  logic [WideW-1:0] mag_w, y3_w, r_w, max_w;
  // Exact wide intermediates of which the rounded results keep the low bits
  // (the top bits are zero by construction).
  /* verilator lint_off UNUSEDSIGNAL */
  logic [WideW-1:0] m_w, r_round;
  /* verilator lint_on UNUSEDSIGNAL */
  integer b;

  always_comb begin
    mag = x_i;
    mag_w = {{(WideW - W){1'b0}}, mag};
    max_w = {{(WideW - W){1'b0}}, Max};
    k = '0;
    for (b = 0; b < W - 1; b = b + 1) begin
      if (mag[b]) k = b[6:0];
    end
    // Mantissa to Q1.39, rounded half up when bits are dropped.
    if (k > 7'd39) begin
      m_w = (mag_w + (One << (k - 7'd40))) >> (k - 7'd39);
    end else begin
      m_w = mag_w << (7'd39 - k);
    end
    m_round = m_w[40:0];
    k_adj = k;
    m = m_round[39:0];
    if (m_round[40]) begin  // rounded up to 2.0
      m = m_round[40:1];
      k_adj = k + 7'd1;
    end
    y0 = {1'b0, seed(m[38:33]), 45'd0};
    y1 = newton(m, y0);
    y2 = newton(m, y1);
    y3 = newton(m, y2);
    y3_w = {{(WideW - 62){1'b0}}, y3};
    r_round = (y3_w + (One << 19)) >> 20;
    r = r_round[40:0];
    r_w = {{(WideW - 41){1'b0}}, r};
    sh = TwoF - $signed({3'b000, k_adj}) - 10'sd40;
    bad_o = 1'b0;
    shifted = '0;
    if (x_i <= 0) begin
      y_o = Max;
      bad_o = 1'b1;
    end else begin
      if (sh >= 0) begin
        shifted = (sh >= 23) ? {WideW{1'b1}} : (r_w << sh);
      end else begin
        shifted = (-sh >= 60) ? '0 : ((r_w + (One << (-sh - 1))) >> (-sh));
      end
      if (shifted > max_w) begin
        y_o = Max;
        bad_o = 1'b1;
      end else begin
        y_o = shifted[W-1:0];
      end
    end
  end

endmodule

`default_nettype wire
