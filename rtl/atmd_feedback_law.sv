// Feedback law u = -(g_p p + g_v v), bit-exact to hls/feedback_law.hpp
// (combinational).
//
//   p = x' (position) or a_f widened to Q10.46 (acceleration)      56 b
//   relative: p = sat56(p_abs - p_tab), v = sat56(v_abs - v_tab)    Q10.46
//   g_p p, g_v v: Q8.40 x Q10.46 -> Q18.86 (104 b), summed, negated (exact)
//   force_o = sat48(floor((-(g_p p + g_v v) + 2^45) / 2^46))       Q8.40 DAC FS
`default_nettype none

module atmd_feedback_law (
  input  logic               relative_i,
  input  logic               position_i,
  input  logic signed [47:0] gp_i,     // Q8.40
  input  logic signed [47:0] gv_i,     // Q8.40
  input  logic signed [47:0] a_tab_i,  // Q4.44
  input  logic signed [55:0] v_tab_i,  // Q10.46
  input  logic signed [55:0] x_tab_i,
  input  logic signed [47:0] a_abs_i,
  input  logic signed [55:0] v_abs_i,
  input  logic signed [55:0] x_abs_i,
  output logic signed [47:0] force_o   // Q8.40
);

  localparam logic signed [56:0] DiffMax = (57'sd1 <<< 55) - 57'sd1;
  localparam logic signed [56:0] DiffMin = -(57'sd1 <<< 55);
  localparam logic signed [107:0] OutMax = (108'sd1 <<< 47) - 108'sd1;
  localparam logic signed [107:0] OutMin = -(108'sd1 <<< 47);

  logic signed [55:0]  p_tab, p_abs, p, v, p_rel, v_rel;
  logic signed [56:0]  p_d, v_d;
  logic signed [107:0] prod_p, prod_v, neg_sum, rounded;

  always_comb begin
    // a_f (Q4.44) into the integrator format Q10.46: exact.
    p_tab = position_i ? x_tab_i : {{6{a_tab_i[47]}}, a_tab_i, 2'b00};
    p_abs = position_i ? x_abs_i : {{6{a_abs_i[47]}}, a_abs_i, 2'b00};
    // Relative differences, exact in 57 bits, saturated back to Q10.46.
    p_d = {p_abs[55], p_abs} - {p_tab[55], p_tab};
    v_d = {v_abs_i[55], v_abs_i} - {v_tab_i[55], v_tab_i};
    p_rel = (p_d > DiffMax) ? DiffMax[55:0] : (p_d < DiffMin) ? DiffMin[55:0] : p_d[55:0];
    v_rel = (v_d > DiffMax) ? DiffMax[55:0] : (v_d < DiffMin) ? DiffMin[55:0] : v_d[55:0];
    p = relative_i ? p_rel : p_abs;
    v = relative_i ? v_rel : v_abs_i;
    prod_p = {{60{gp_i[47]}}, gp_i} * {{52{p[55]}}, p};
    prod_v = {{60{gv_i[47]}}, gv_i} * {{52{v[55]}}, v};
    neg_sum = -(prod_p + prod_v);
    rounded = (neg_sum + (108'sd1 <<< 45)) >>> 46;
    if (rounded > OutMax) begin
      force_o = OutMax[47:0];
    end else if (rounded < OutMin) begin
      force_o = OutMin[47:0];
    end else begin
      force_o = rounded[47:0];
    end
  end

endmodule

`default_nettype wire
