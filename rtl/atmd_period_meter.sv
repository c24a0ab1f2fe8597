// Period measurement of the excitation reference, bit-exact to
// hls/period_meter.hpp. All of a period's update is combinational (the *_d
// signals, also the outputs: the fast path sees this sample's result) and
// is registered on strobe_i.
//
//   ref_i (Q1.23) --hysteresis arm--> rising crossing prev < 0 <= ref
//     d = ref - prev (Q26.38) -> atmd_reciprocal -> inv
//     offset = sat48(round(-ref * inv, 32 b))            Q16.32 in (-1, 0]
//     period = since + offset - offset_last              Q16.32 samples
//     ring of the last N periods (N = 1..8), sum (Q20.32, exact)
//     mean = sat48(round(sum * round(2^44 / N), 32 b))   Q16.32
//     fe = sat40(round(fs * reciprocal(mean), 32 b))     Q8.32 Hz
`default_nettype none

// atmd_core.sv (with the coefficient engine, next) will instantiate this
// beside atmd_fast_path; until then it is a second top in rtl/.
/* verilator lint_off MULTITOP */
module atmd_period_meter (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  logic               strobe_i,
  input  logic signed [23:0] ref_i,           // Q1.23
  input  logic signed [23:0] hysteresis_i,    // Q1.23, >= 0
  input  logic        [3:0]  average_i,       // 1..8
  input  logic        [31:0] timeout_i,       // samples
  input  logic signed [47:0] period_min_i,    // Q16.32
  input  logic signed [47:0] period_max_i,    // Q16.32
  input  logic signed [63:0] fs_i,            // Q20.44 Hz
  output logic signed [39:0] fe_o,            // Q8.32 Hz
  output logic signed [47:0] period_o,        // Q16.32
  output logic               valid_o,
  output logic               ref_lost_o,
  output logic               updated_o,
  output logic               math_error_o
);

  // State
  logic               armed_q, have_prev_q, have_cross_q;
  logic signed [23:0] prev_q;
  logic        [31:0] since_q;
  logic signed [47:0] offset_last_q;
  logic signed [47:0] periods_q [8];
  logic        [2:0]  head_q;
  logic        [3:0]  good_q;
  logic signed [39:0] fe_q;
  logic signed [47:0] period_avg_q;
  logic               valid_q, ref_lost_q, math_error_q;

  // Next state
  logic               armed_d, have_cross_d;
  logic        [31:0] since_d;
  logic signed [47:0] offset_last_d;
  logic signed [47:0] periods_d [8];
  logic        [2:0]  head_d;
  logic        [3:0]  good_d;
  logic signed [39:0] fe_d;
  logic signed [47:0] period_avg_d;
  logic               valid_d, ref_lost_d, math_error_d, updated_d;
  logic               math_error_pre;  // before the period reciprocal's flag

  // Datapath
  logic        [3:0]  n_avg;
  logic               crossing;
  logic signed [63:0] d, inv;
  logic               bad_d, bad_p;
  logic signed [87:0] r_inv, offset_r;
  logic signed [47:0] offset;
  logic signed [49:0] period_exact;
  logic signed [47:0] period;
  logic signed [51:0] sum;
  logic signed [95:0] mean_exact, mean_r;
  logic signed [63:0] mean_slow, inv_p;
  logic signed [127:0] fe_exact, fe_r;
  logic signed [63:0] inv_n;

  atmd_reciprocal #(.W(64), .F(38)) u_recip_crossing (.x_i(d), .y_o(inv), .bad_o(bad_d));
  atmd_reciprocal #(.W(64), .F(44)) u_recip_period (.x_i(mean_slow), .y_o(inv_p), .bad_o(bad_p));

  always_comb begin
    n_avg = (average_i < 4'd1) ? 4'd1 : (average_i > 4'd8) ? 4'd8 : average_i;
    case (n_avg)
      4'd1: inv_n = 64'sd17592186044416;
      4'd2: inv_n = 64'sd8796093022208;
      4'd3: inv_n = 64'sd5864062014805;
      4'd4: inv_n = 64'sd4398046511104;
      4'd5: inv_n = 64'sd3518437208883;
      4'd6: inv_n = 64'sd2932031007403;
      4'd7: inv_n = 64'sd2513169434917;
      default: inv_n = 64'sd2199023255552;
    endcase

    armed_d = armed_q;
    have_cross_d = have_cross_q;
    since_d = since_q;
    offset_last_d = offset_last_q;
    for (int k = 0; k < 8; k++) periods_d[k] = periods_q[k];
    head_d = head_q;
    good_d = good_q;
    period_avg_d = period_avg_q;
    valid_d = valid_q;
    ref_lost_d = ref_lost_q;
    math_error_pre = math_error_q;
    updated_d = 1'b0;

    if (have_cross_q && since_q < timeout_i) since_d = since_q + 32'd1;
    if (ref_i < -hysteresis_i) armed_d = 1'b1;
    crossing = armed_d && have_prev_q && prev_q < 0 && ref_i >= 0;

    // The crossing's interpolation (computed every sample, used on a crossing).
    r_inv = ref_i * inv;  // Q27.61, exact: signed operands widened by the context
    offset_r = (-r_inv + (88'sd1 <<< 28)) >>> 29;                             // Q.32
    if (offset_r > ((88'sd1 <<< 47) - 88'sd1)) offset = 48'sh7fff_ffff_ffff;
    else if (offset_r < -(88'sd1 <<< 47)) offset = -48'sh7fff_ffff_ffff - 48'sd1;
    else offset = offset_r[47:0];
    period_exact = {2'b00, since_d[15:0], 32'd0} + {{2{offset[47]}}, offset} -
                   {{2{offset_last_q[47]}}, offset_last_q};
    if (period_exact > ((50'sd1 <<< 47) - 50'sd1)) period = 48'sh7fff_ffff_ffff;
    else if (period_exact < -(50'sd1 <<< 47)) period = -48'sh7fff_ffff_ffff - 48'sd1;
    else period = period_exact[47:0];

    sum = '0;
    mean_exact = '0;
    mean_r = '0;
    if (crossing) begin
      armed_d = 1'b0;
      if (have_cross_q && since_d < timeout_i) begin
        if (period >= period_min_i && period <= period_max_i) begin
          for (int k = 0; k < 8; k++) begin
            if (3'(k) == head_q) periods_d[k] = period;
          end
          head_d = ({1'b0, head_q} + 4'd1 >= n_avg) ? 3'd0 : head_q + 3'd1;
          if (good_q < n_avg) good_d = good_q + 4'd1;
        end else begin
          good_d = '0;
        end
        if (good_d == n_avg) begin
          for (int k = 0; k < 8; k++) begin
            if (4'(k) < n_avg) sum = sum + {{4{periods_d[k][47]}}, periods_d[k]};
          end
          mean_exact = sum * inv_n;  // Q.76, exact
          mean_r = (mean_exact + (96'sd1 <<< 43)) >>> 44;
          if (mean_r > ((96'sd1 <<< 47) - 96'sd1)) period_avg_d = 48'sh7fff_ffff_ffff;
          else if (mean_r < -(96'sd1 <<< 47)) period_avg_d = -48'sh7fff_ffff_ffff - 48'sd1;
          else period_avg_d = mean_r[47:0];
          valid_d = 1'b1;
          updated_d = 1'b1;  // fe follows below, from the period's reciprocal
        end
      end
      math_error_pre = math_error_pre || bad_d;
      have_cross_d = 1'b1;
      ref_lost_d = 1'b0;
      since_d = '0;
      offset_last_d = offset;
    end
    if (have_cross_d && since_d >= timeout_i) begin
      have_cross_d = 1'b0;
      good_d = '0;
      valid_d = 1'b0;
      ref_lost_d = 1'b1;
    end
  end

  // The divisions, outside the state block (each reciprocal's input is formed
  // apart from the block that uses its output).
  assign d = {{25{ref_i[23]}}, ref_i, 15'd0} - {{25{prev_q[23]}}, prev_q, 15'd0};  // Q26.38
  assign mean_slow = {{4{period_avg_d[47]}}, period_avg_d, 12'd0};  // Q16.32 -> Q20.44, exact

  always_comb begin
    fe_exact = fs_i * inv_p;  // Q.88, exact
    fe_r = (fe_exact + (128'sd1 <<< 55)) >>> 56;
    fe_d = fe_q;
    if (updated_d) begin
      if (fe_r > ((128'sd1 <<< 39) - 128'sd1)) fe_d = 40'sh7f_ffff_ffff;
      else if (fe_r < -(128'sd1 <<< 39)) fe_d = -40'sh7f_ffff_ffff - 40'sd1;
      else fe_d = fe_r[39:0];
    end
    math_error_d = math_error_pre || (updated_d && bad_p);
  end

  assign fe_o = fe_d;
  assign period_o = period_avg_d;
  assign valid_o = valid_d;
  assign ref_lost_o = ref_lost_d;
  assign updated_o = updated_d;
  assign math_error_o = math_error_d;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      armed_q <= 1'b0;
      have_prev_q <= 1'b0;
      have_cross_q <= 1'b0;
      prev_q <= '0;
      since_q <= '0;
      offset_last_q <= '0;
      for (int k = 0; k < 8; k++) periods_q[k] <= '0;
      head_q <= '0;
      good_q <= '0;
      fe_q <= '0;
      period_avg_q <= '0;
      valid_q <= 1'b0;
      ref_lost_q <= 1'b1;
      math_error_q <= 1'b0;
    end else if (strobe_i) begin
      armed_q <= armed_d;
      have_prev_q <= 1'b1;
      have_cross_q <= have_cross_d;
      prev_q <= ref_i;
      since_q <= since_d;
      offset_last_q <= offset_last_d;
      for (int k = 0; k < 8; k++) periods_q[k] <= periods_d[k];
      head_q <= head_d;
      good_q <= good_d;
      fe_q <= fe_d;
      period_avg_q <= period_avg_d;
      valid_q <= valid_d;
      ref_lost_q <= ref_lost_d;
      math_error_q <= math_error_d;
    end
  end

endmodule
/* verilator lint_on MULTITOP */

`default_nettype wire
